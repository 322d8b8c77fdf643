format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28944525130410348
  theta_minus: 0.18867649916054388
bezier:
  degree: 5
  coefficients:
    q31: [-1.0714104514398843, -1.774207111645306, -0.44732530019821165, -0.21303181577985242, 0.2811907658097752, -0.25428457117901337]
    q32: [-0.25428457117901337, -1.1055952330376835, 1.5, -1.5, -1.4999970000014999, -1.0714104514398843]
    q41: [0.97705243110941598, 1.0969105017419303, 1.4437676585949549e-18, 0, 0, 0.29904417151696866]
    q42: [0.29904417151696866, 0.70080053405491216, 1.8, 1.8, 1.8, 0.97705243110941598]
properties:
  dtheta_plus: 0.30003094677019271
  step_length: 0.34999999999999992
  step_height: 0.10000000000000001
  step_duration: 1.1666833783650739
  speed: 0.29999570276767867
  max_abs_torque: 90.672847096161618
  min_normal_force_mg: 1.1858067962930146
  max_friction_ratio: 0.24816856113115335
  swing_clearance_mid: 0.34228867961559889
  cost_of_transport: 1.0218903869392122
  torque_cost: 10951.180145694259
  zero_dynamics_eigenvalue: 0.57015630877863177
  impact_friction_ratio: 0.32468774573431031
  liftoff_velocity: 0.10760536135064372
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 10951.3
  max_constraint_violation: 2.03759e-06
  feasible: true
  evaluations: 3928
  seconds: 0.953879
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: -1.37876e-06
  constraint.eigenvalue: -0.329844
  constraint.phase_velocity: -1.25047
  constraint.torque_q31: -0.805329
  constraint.torque_q32: -0.925096
  constraint.torque_q41: -0.634596
  constraint.torque_q42: -0.988083
  constraint.normal_force: -0.985807
  constraint.friction+: -0.504746
  constraint.friction-: -0.4176
  constraint.torso: -1.31801e-07
  constraint.clearance: 2.54788e-07
  constraint.corner_current_back: -4.73071
  constraint.corner_target_near: -2.52661
  constraint.clearance_mid: -5.84577
  constraint.swing_descent: -28.3132
  constraint.impact_friction+: -0.166743
  constraint.impact_friction-: -0.784378
  constraint.liftoff: -0.26296
  constraint.speed_min: 2.03759e-06
