# The speed run's controller settings (scripts/competition.sh speed-run): the 0.4 m/s cap of
# config/botlab.yaml is a default, not a limit (the wheels allow 0.84 m/s). Measured runs:
# tests/competition/README.md.
motion:
  carrot:
    max_speed: 0.6
    lookahead: 0.25
