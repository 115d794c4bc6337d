# A reduced F-16 study for the out-of-memory test (tests/oom/test_oom.c): two speeds at sea
# level, one CG, with the nonlinear Dutch-roll test (shortened), so one run goes through the
# analysis loader, trim, linearization, modes, Levels, simulation, log decrement and reports.
# 100 ft/s does not trim: a failed trim is a result, not an allocation failure.
hqkit_analysis: 1
name: f16-small
model: ../../../models/f16/f16.yaml
aircraft_class: IV
category: B
datasets: [textbook]
mass_cases: [nominal]
cg_mac: [0.35]
dutch_roll_test: {settle: 2 s, width: 1 s, amplitude: 5 deg, duration: 20 s, step: 0.02 s}
grid:
  altitude: [0 ft]
  tas: [502 ft/s, 100 ft/s]
  gamma: 0 deg
