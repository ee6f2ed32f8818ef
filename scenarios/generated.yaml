# A generated building (sim/generator): the generator: section stands for world, objects and robot, which are
# drawn from its seed when the file is loaded; `smartobj generate --seed 7 --rooms 5 --out FILE` writes the same
# building out as a plain file. Sweep buildings with
#   smartobj mc scenarios/generated.yaml --runs 2 --vary generator.seed=1..30
# Every other section is laid over the generated scenario (nested keys merge), so the run below keeps the
# generated duration and only the mission's sections given here change.
generator: {seed: 7, width_m: 14, height_m: 9, rooms: 5, objects: 8, dummies: 12, lighting: normal}

run: {seed: 1}

# The robot's filter is told the walls, as in the office.
slam: {wall_losses: true}
