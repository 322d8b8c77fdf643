format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43066279250684025
  theta_minus: 0.35069631937901952
bezier:
  degree: 5
  coefficients:
    q31: [-1.2769021903140145, -1.8669009121220388, -1.0877065341107854, 0.942800571681218, -0.086745491779008907, 0.044988747295647585]
    q32: [0.044988747295647585, 0.11695616549857807, 0.98257426747919741, -1.4999999999999998, -1.3729606230193903, -1.2769021903140145]
    q41: [1.2, 1.3801924510564942, 2.9841104073054601e-17, 5.8048027792419113e-17, 1.3900621990650048, 0.11893634855239502]
    q42: [0.11893634855239502, -1.0806717491286615, 1.8, 1.8, 1.8, 1.2]
properties:
  dtheta_plus: 0.79460859588721244
  step_length: 0.54999999999999993
  step_height: 0.14999999999999999
  step_duration: 1.3542945160835071
  speed: 0.40611550402681124
  max_abs_torque: 150.00001666399595
  min_normal_force_mg: 0.31419263351512433
  max_friction_ratio: 0.50000034350689826
  swing_clearance_mid: 0.17500650796642175
  cost_of_transport: 0.84953308441903774
  torque_cost: 9865.5619112813092
  zero_dynamics_eigenvalue: 0.55308009761019594
  impact_friction_ratio: 0.20484510036103712
  liftoff_velocity: 0.073837511728769539
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9865.53
  max_constraint_violation: 6.31714e-06
  feasible: true
  evaluations: 1345
  seconds: 0.226078
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.16962e-06
  constraint.eigenvalue: -0.34692
  constraint.phase_velocity: -1.8031
  constraint.torque_q31: -0.772156
  constraint.torque_q32: -0.666952
  constraint.torque_q41: 6.31714e-06
  constraint.torque_q42: -0.917271
  constraint.normal_force: -0.114191
  constraint.friction+: -0.314091
  constraint.friction-: 2.19382e-06
  constraint.torso: -9.94578e-09
  constraint.reach: -1.04616e-08
  constraint.clearance: 3.29462e-09
  constraint.corner_current_back: -3.23077
  constraint.corner_target_near: -2.56325
  constraint.clearance_mid: -2.50013
  constraint.swing_descent: -15.8535
  constraint.impact_friction+: -0.289151
  constraint.impact_friction-: -0.690507
  constraint.liftoff: -0.0975109
  constraint.speed_min: -0.353828
