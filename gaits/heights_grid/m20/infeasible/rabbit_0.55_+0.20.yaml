format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.54612165644173294
  theta_minus: 0.26460201395131633
bezier:
  degree: 5
  coefficients:
    q31: [-1.3386235725219739, -2.5172371216681286, -0.7630513175544209, -0.59006232978018469, 0.59215760203599332, -0.071323675284911708]
    q32: [-0.071323675284911708, -1.1637739802791556, 1.4999999999958933, -1.5, -1.5, -1.3386235725219739]
    q41: [1.2000012, 1.7255326667155431, 4.1743674489280735e-12, 1.7999999999230778, 3.5590558278286721e-12, 0.28684874631197399]
    q42: [0.28684874631197399, 0.72030060387412331, 1.7999999999976894, 1.7999999999996839, 1.7999999999989753, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.54999999999999993
  step_height: 0.20000000000000001
  step_duration: 810723.67039304809
  speed: 6.7840624381098145e-07
  max_abs_torque: 100.34966339343724
  min_normal_force_mg: 1.1157487586297075
  max_friction_ratio: 0.42980831101425121
  swing_clearance_mid: 0.22182130606536204
  cost_of_transport: 1.0983960090024969
  torque_cost: 10217257567.759441
  zero_dynamics_eigenvalue: 0.39291479017750797
  impact_friction_ratio: 0.12388479791207098
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 29553
  max_constraint_violation: 0.613843
  feasible: false
  evaluations: 1671
  seconds: 0.318281
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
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
  constraint.periodicity: -0.613843
  constraint.eigenvalue: -0.507085
  constraint.phase_velocity: 0.000292434
  constraint.torque_q31: 0.392372
  constraint.torque_q32: -0.596224
  constraint.torque_q41: -0.109327
  constraint.torque_q42: -0.975586
  constraint.normal_force: -0.740867
  constraint.friction+: -0.177197
  constraint.friction-: 0.0456461
  constraint.torso: 0.120529
  constraint.reach: -0.111024
  constraint.clearance: 0.125419
  constraint.corner_current_back: -3.65872
  constraint.corner_target_near: -2.42045
  constraint.clearance_mid: -3.43643
  constraint.swing_descent: -20.6853
  constraint.impact_friction+: -0.373262
  constraint.impact_friction-: -0.619152
  constraint.liftoff: -0.0833101
  constraint.speed_min: -0.118462
