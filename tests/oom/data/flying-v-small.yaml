# A reduced Flying-V study for the out-of-memory test (tests/oom/test_oom.c): one condition, one
# mass case, one dataset, with the lowest-trimmable-speed search and the plan view of the
# geometry (the AVL reader), so their allocations are injected too.
hqkit_analysis: 1
name: flying-v-small
model: ../../../models/flying-v/flying-v.yaml
geometry: ../../../models/flying-v/flying-v.avl
aircraft_class: III
category: C
datasets: [vlm]
stall_speed: {altitude: 0 m, tolerance: 0.5 m/s}
conditions:
  - name: M 0.25 MLW
    mach: 0.25
    altitude: 0 m
    mass_case: MLW_forw1
