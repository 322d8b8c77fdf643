format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37684461064679592
  theta_minus: 0.3948806803593175
bezier:
  degree: 5
  coefficients:
    q31: [-0.74108705552507115, -1.294554407444549, -0.53537287280910584, 0.73480461707473432, 0.17812337092252026, 0.15154387355117097]
    q32: [0.15154387355117097, -0.26842662786663984, -0.23657003568994375, -0.73996851537573849, -0.8101248902321212, -0.74108705552507115]
    q41: [0.24181127614025738, 0.66971498321358003, 0, 0, 3.399778492041948e-19, 9.0933619099179438e-20]
    q42: [9.0933619099179438e-20, 0.12535810976441333, 1.056221575850925, 1.7822251023379942, 0.42427248155034009, 0.24181127614025738]
properties:
  dtheta_plus: 0.73013559947411433
  step_length: 0.60000000000000009
  step_duration: 1.3415567860158617
  speed: 0.44724159741450265
  max_abs_torque: 44.933705272772158
  min_normal_force_mg: 0.76204924896544701
  max_friction_ratio: 0.48050918197790154
  swing_clearance_mid: 0.095274415487874298
  cost_of_transport: 0.17559441664854772
  torque_cost: 1248.6973414992588
  zero_dynamics_eigenvalue: 0.5457060686904891
  impact_friction_ratio: 0.25206837307967594
  liftoff_velocity: 0.32139725880055248
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1248.69
  max_constraint_violation: 2.90859e-06
  feasible: true
  evaluations: 1547
  seconds: 0.382403
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.53073e-06
  constraint.eigenvalue: -0.354294
  constraint.phase_velocity: -2.0904
  constraint.torque_q31: -0.911506
  constraint.torque_q32: -0.995719
  constraint.torque_q41: -0.991604
  constraint.torque_q42: -0.995012
  constraint.normal_force: -0.562049
  constraint.friction+: -0.0148525
  constraint.friction-: -0.282426
  constraint.torso: -0.253778
  constraint.contact_pull: 2.90859e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0968046
  constraint.clearance_mid: -0.905488
  constraint.swing_descent: -5.61337
  constraint.touchdown_forward: 2.52687e-12
  constraint.impact_friction+: -0.729257
  constraint.impact_friction-: -0.240412
  constraint.liftoff: -0.252529
  constraint.speed_min: -0.490865
