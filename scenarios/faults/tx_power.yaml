# The office, with the teapot's mote transmitting at -25 dBm (a weak battery, a bad antenna) from the start.
# Copes: the mote is mapped from fewer, weaker packets; the mission still finds it or gives it up with a reason.
base: ../office.yaml
faults:
  - {kind: tx_power, at_s: 0, mote: teapot, tx_power_dbm: -25}
