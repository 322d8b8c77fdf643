format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31437072374702985
  theta_minus: 0.52366305021807324
bezier:
  degree: 5
  coefficients:
    q31: [-0.20226748497255148, -0.78847060915204636, 0.10602274588843032, 0.8312248021830162, 0.29005784077015789, 0.15815935449476359]
    q32: [0.15815935449476359, -0.39912411695651218, -0.30086671582012836, -0.32263654905302153, -0.06517108584046738, -0.20226748497255148]
    q41: [0.028204575075127587, 0.13447035337118499, 0, 0.36868897820406266, 0.87162578862393292, 0.98341844407070367]
    q42: [0.98341844407070367, 0.9524739575716511, 1.6039180096022703, 1.763346870149074, 3.2631944292971921e-19, 0.028204575075127587]
properties:
  dtheta_plus: 0.6565178047775585
  step_length: 0.60000000000000009
  step_height: -0.14999999999999999
  step_duration: 1.4014597260350901
  speed: 0.42812503909582711
  max_abs_torque: 66.616864380525627
  min_normal_force_mg: 0.82857190492225441
  max_friction_ratio: 0.49770093908234153
  swing_clearance_mid: 0.13610034390574804
  cost_of_transport: 0.31320452333808951
  torque_cost: 2751.3038641937746
  zero_dynamics_eigenvalue: 0.52398693690572518
  impact_friction_ratio: 0.28494975963453062
  liftoff_velocity: 0.31703552006556546
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2751.29
  max_constraint_violation: 4.89802e-06
  feasible: true
  evaluations: 5389
  seconds: 1.39277
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -2.9545e-06
  constraint.eigenvalue: -0.376013
  constraint.phase_velocity: -1.11221
  constraint.torque_q31: -0.901169
  constraint.torque_q32: -0.99284
  constraint.torque_q41: -0.802998
  constraint.torque_q42: -0.985607
  constraint.normal_force: -0.628797
  constraint.friction+: -0.00213103
  constraint.friction-: -0.335745
  constraint.torso: -0.326621
  constraint.contact_pull: 4.89802e-06
  constraint.reach: -0.4
  constraint.clearance: 7.22145e-10
  constraint.corner_previous_front: -0.0334212
  constraint.corner_current_front: -2.32196
  constraint.clearance_mid: -1.72201
  constraint.swing_descent: -5.38832
  constraint.touchdown_forward: -5.86466e-09
  constraint.impact_friction+: -0.7549
  constraint.impact_friction-: -0.206818
  constraint.liftoff: -0.195388
  constraint.speed_min: -0.427166
