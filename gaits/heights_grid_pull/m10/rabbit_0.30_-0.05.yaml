format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17659215068327064
  theta_minus: 0.21454593666214494
bezier:
  degree: 5
  coefficients:
    q31: [-0.24591204449265341, -0.079642983189620681, -0.10371656125955855, 0.21693989246619319, -0.1442120937568197, -0.11463117796399371]
    q32: [-0.11463117796399371, -0.11027319234285375, -0.47532003658416372, -0.96547953253673968, -0.54407244276782274, -0.24591204449265341]
    q41: [0.17935023608640971, 0.031874765613085415, 0, 2.3797802311121934e-14, 0.52885819624714292, 0.69906467771992142]
    q42: [0.69906467771992142, 0.85194530471660035, 1.0289862787650079, 1.8, 0.56278018734402302, 0.17935023608640971]
properties:
  dtheta_plus: 0.67537652111564794
  step_length: 0.29999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.99998189950893646
  speed: 0.30000543024560911
  max_abs_torque: 43.639060191808447
  min_normal_force_mg: 0.98650113577716581
  max_friction_ratio: 0.33634690440523829
  swing_clearance_mid: 0.12362428269104564
  cost_of_transport: 0.34342905399070195
  torque_cost: 1436.3763998226302
  zero_dynamics_eigenvalue: 0.57878368890770793
  impact_friction_ratio: 0.094421565674106631
  liftoff_velocity: 0.40796120139768693
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1436.38
  max_constraint_violation: 4.62873e-06
  feasible: true
  evaluations: 867
  seconds: 0.2114
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.05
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
  constraint.periodicity: 3.99513e-06
  constraint.eigenvalue: -0.321216
  constraint.phase_velocity: -0.468593
  constraint.torque_q31: -0.921974
  constraint.torque_q32: -0.980206
  constraint.torque_q41: -0.91603
  constraint.torque_q42: -0.992406
  constraint.normal_force: -0.786881
  constraint.friction+: -0.200618
  constraint.friction-: -0.45166
  constraint.torso: -0.937827
  constraint.contact_pull: 4.62873e-06
  constraint.reach: -0.4
  constraint.clearance: -3.2653e-07
  constraint.corner_previous_front: 1.70882e-06
  constraint.corner_current_front: -2.06539
  constraint.clearance_mid: -1.47249
  constraint.swing_descent: -6.49321
  constraint.touchdown_forward: 3.59319e-06
  constraint.impact_friction+: -0.591789
  constraint.impact_friction-: -0.403782
  constraint.liftoff: -0.380375
  constraint.speed_min: -9.50885e-08
