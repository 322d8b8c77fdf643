format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16669085186775268
  theta_minus: 0.22384897939594262
bezier:
  degree: 5
  coefficients:
    q31: [-0.21213808630682979, -0.03000481402486746, -0.10040139114626369, 0.1475753925166042, -0.11506692748458563, -0.078927096151217943]
    q32: [-0.078927096151217943, -0.079542281364070919, -0.66990518178614689, -1.0594785844849566, -0.5412767784689676, -0.21213808630682979]
    q41: [0.1568290444550493, -0.00040875802541048833, 0, 0, 0.48958694276180797, 0.67148672667121623]
    q42: [0.67148672667121623, 0.85615717672720248, 1.2597989327394716, 1.7999999999999963, 0.57881172461527397, 0.1568290444550493]
properties:
  dtheta_plus: 0.67565647970089182
  step_length: 0.29999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.99998713111637871
  speed: 0.30000386071476942
  max_abs_torque: 49.881001467816176
  min_normal_force_mg: 1.1579464006944236
  max_friction_ratio: 0.30401276966844742
  swing_clearance_mid: 0.14057062810222426
  cost_of_transport: 0.39253946713832177
  torque_cost: 1754.1587179278224
  zero_dynamics_eigenvalue: 0.56444950726771692
  impact_friction_ratio: 0.095653882812042124
  liftoff_velocity: 0.43289142666926089
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1754.16
  max_constraint_violation: 5.5144e-06
  feasible: true
  evaluations: 952
  seconds: 0.188231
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
  constraint.periodicity: 3.1767e-06
  constraint.eigenvalue: -0.33555
  constraint.phase_velocity: -0.363252
  constraint.torque_q31: -0.948722
  constraint.torque_q32: -0.952483
  constraint.torque_q41: -0.890678
  constraint.torque_q42: -0.994586
  constraint.normal_force: -0.959694
  constraint.friction+: -0.282775
  constraint.friction-: -0.575984
  constraint.torso: -0.940716
  constraint.contact_pull: 5.5144e-06
  constraint.reach: -0.4
  constraint.clearance: -3.822e-07
  constraint.corner_previous_front: 4.2914e-08
  constraint.corner_current_front: -2.3906
  constraint.clearance_mid: -1.81141
  constraint.swing_descent: -6.51041
  constraint.touchdown_forward: 3.92254e-06
  constraint.impact_friction+: -0.592947
  constraint.impact_friction-: -0.402509
  constraint.liftoff: -0.389295
  constraint.speed_min: -4.51711e-07
