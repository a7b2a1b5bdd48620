# The paper's evaluation (TANGO, ICRA 2025, Tables I and III): the reference's
# tango.yaml settings in tango's keys (docs/reference.md §16). Every other key keeps its default;
# `tango config show --config configs/tango.yaml` prints the full resolved settings.
#   tango eval --dataset DIR --config configs/tango.yaml --out results
controllers: [robohop, tango, tango-noswitch]
goal_sources: [gt-metric, gt-topological]
difficulties: [easy, hard, full]
goals: [teach]
max_steps: 500              # Table III uses 250: --max-steps 250 --difficulty hard
success_distance_m: 1.0     # geodesic to the last teach pose
perception_preset: classical  # no-gt without weights; `dnn` with ONNX models (docs/models.md)

tango:                      # docs/reference.md §11
  bev:
    cell_size_m: 0.125
    erosion_cells: 2
    blur_cells: 5
    cost_scale: 1000
  v_m: 0.05
  kp: 0.25
  ki: 0.0
  kd: 0.0
  min_free_cells: 10
  auto_switch: true
  fallback:                 # docs/reference.md §11.8: gain 1, tau 10, 0.01 m per step
    gain: 1.0
    tau: 10.0
    v_m: 0.01
robohop:                    # docs/reference.md §12: the evaluation's gain 1, tau 5
  gain: 1.0
  tau: 5.0
  v_m: 0.05
map:
  window: 3                 # docs/reference.md §7.4
topological:                # docs/reference.md §8-9
  localizer:
    loc_radius: 4
    reloc_rad_add: 2
    reloc_rad_max: 15
    history_size: 8
  planner:
    use_goal_nbrs: true
gt_metric:                  # docs/reference.md §10.1
  samples_per_instance: 20
  min_area_fraction: 0.001
