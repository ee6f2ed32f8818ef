# A generated building (sim/generator): the generator: section stands for world and objects (and the robot's
# start), drawn from its seed when the file is loaded; `smartobj generate --seed 7 --rooms 5 --out FILE` writes
# the same building as a plain file. Sweep buildings with
#   smartobj mc scenarios/generated.yaml --runs 2 --vary generator.seed=1..30
# The sections below are laid over the generated scenario key by key: run takes this seed (its duration is the
# loader's default for a mission, which scales with the floor and the objects).
generator: {seed: 7, width_m: 14, height_m: 9, rooms: 5, objects: 8, dummies: 12, lighting: normal}

run: {seed: 1}
