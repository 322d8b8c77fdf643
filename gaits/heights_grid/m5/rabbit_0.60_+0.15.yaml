format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47194809877333266
  theta_minus: 0.38585689922129129
bezier:
  degree: 5
  coefficients:
    q31: [-1.3888913860233161, -2.0004839692393164, -0.68104474469176857, 0.47322626459945999, -0.13587038918119326, -0.022434311762134174]
    q32: [-0.022434311762134174, 0.031035545935702645, 1.2976422089352824, -1.5, -1.3048380073750765, -1.3888913860233161]
    q41: [1.2, 1.4105577427941185, 2.6283366178851935e-18, 5.1608129289428418e-19, 1.4778548123924684, 0.18269584746688369]
    q42: [0.18269584746688369, -1.0025402061243656, 1.8, 1.7939613419522455, 1.7824482788153173, 1.2]
properties:
  dtheta_plus: 0.89775377347907648
  step_length: 0.59999999999999987
  step_height: 0.14999999999999999
  step_duration: 1.3479848525844391
  speed: 0.44510885923505972
  max_abs_torque: 150.00000551968799
  min_normal_force_mg: 0.32036244590326474
  max_friction_ratio: 0.50000015006812148
  swing_clearance_mid: 0.21058707140078528
  cost_of_transport: 0.81141576161605011
  torque_cost: 9675.0961251780554
  zero_dynamics_eigenvalue: 0.55508643380861367
  impact_friction_ratio: 0.050390090576756169
  liftoff_velocity: 0.05581873191381595
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9675.07
  max_constraint_violation: 5.69432e-06
  feasible: true
  evaluations: 3969
  seconds: 0.65497
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.15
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
  constraint.periodicity: -1.95672e-06
  constraint.eigenvalue: -0.344914
  constraint.phase_velocity: -1.38732
  constraint.torque_q31: -0.711116
  constraint.torque_q32: -0.639661
  constraint.torque_q41: 5.69432e-06
  constraint.torque_q42: -0.914161
  constraint.normal_force: -0.120361
  constraint.friction+: -0.244895
  constraint.friction-: 2.0876e-06
  constraint.torso: -4.24066e-11
  constraint.reach: -0.4
  constraint.clearance: 6.94889e-12
  constraint.corner_current_back: -3.45822
  constraint.corner_target_near: -1.02102
  constraint.clearance_mid: -3.21174
  constraint.swing_descent: -12.0571
  constraint.impact_friction+: -0.44904
  constraint.impact_friction-: -0.549693
  constraint.liftoff: -0.0674023
  constraint.speed_min: -0.483764
