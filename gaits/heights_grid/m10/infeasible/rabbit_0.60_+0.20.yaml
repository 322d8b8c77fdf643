format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.55933015228755045
  theta_minus: 0.31751788987593849
bezier:
  degree: 5
  coefficients:
    q31: [-1.6104811499983887, -2.2060504835483177, -0.14213218286654836, -0.23645868458733496, -0.60562338334511701, -0.16441192208470257]
    q32: [-0.16441192208470257, 0.28211685298838229, 1.5, -1.5, -1.4999999999999911, -1.6104811499983887]
    q41: [1.2, 1.611416992669874, 7.9992436285980517e-14, 3.77193068445969e-13, 1.5119126641507536, 0.061557628499605485]
    q42: [0.061557628499605485, -1.5959153434808371, 1.8, 1.7999999999999601, 1.6668344042305225, 1.2]
properties:
  dtheta_plus: 0.47078412516769613
  step_length: 0.59999999999999998
  step_height: 0.20000000000000001
  step_duration: 776010.84809952567
  speed: 7.7318506754050973e-07
  max_abs_torque: 84.135886272863161
  min_normal_force_mg: 0.6924883649136313
  max_friction_ratio: 0.35790500962071004
  swing_clearance_mid: 0.20637290850425544
  cost_of_transport: 0.75775387201416999
  torque_cost: 3326526405.4948001
  zero_dynamics_eigenvalue: 0.43192086150420739
  impact_friction_ratio: 0.27035727920388702
  liftoff_velocity: 0.024129192052370449
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.85112e+09
  max_constraint_violation: 17.8204
  feasible: false
  evaluations: 1158
  seconds: 0.331821
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -0.412645
  constraint.eigenvalue: -0.468079
  constraint.phase_velocity: 17.8204
  constraint.torque_q31: -0.532046
  constraint.torque_q32: -0.791625
  constraint.torque_q41: 1.88065e-05
  constraint.torque_q42: -0.941672
  constraint.normal_force: 0.0679827
  constraint.friction+: -0.288534
  constraint.friction-: 0.156517
  constraint.torso: 2.4043e-12
  constraint.clearance: 0.0883369
  constraint.corner_current_back: -3.34295
  constraint.corner_target_near: 0.0480723
  constraint.clearance_mid: -3.12746
  constraint.swing_descent: -7.93164
  constraint.impact_friction+: -0.743658
  constraint.impact_friction-: -0.221684
  constraint.liftoff: -0.0444234
  constraint.speed_min: 0.999995
