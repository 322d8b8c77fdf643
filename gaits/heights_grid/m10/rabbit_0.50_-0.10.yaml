format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16895403986137691
  theta_minus: 0.48933940862022368
bezier:
  degree: 5
  coefficients:
    q31: [-0.17872134181836377, 0.051271483626382952, 0.10625014209233617, 0.15150843471501108, 0.25947122815655915, 0.31217525563416831]
    q32: [0.31217525563416831, 0.20075675243319768, -0.27252726369302044, -0.82019180696471639, -0.51370606956323184, -0.17872134181836377]
    q41: [0.13339357867671284, -0.051820245798770814, 3.2849128834603844e-18, 2.6129133390557748e-17, 0.21202602962352096, 0.46818728073484983]
    q42: [0.46818728073484983, 0.89622792807190077, 1.8, 1.8, 1.0719425110015364, 0.13339357867671284]
properties:
  dtheta_plus: 1.1024786314584836
  step_length: 0.49999999999999994
  step_height: -0.10000000000000001
  step_duration: 0.61583073188229454
  speed: 0.81191141350114748
  max_abs_torque: 20.626998764473026
  min_normal_force_mg: 0.19235711292857097
  max_friction_ratio: 0.46245734737274707
  swing_clearance_mid: 0.22627474183627072
  cost_of_transport: 0.15432515516567932
  torque_cost: 82.250075979306558
  zero_dynamics_eigenvalue: 0.37124172800216032
  impact_friction_ratio: 0.26848305287522373
  liftoff_velocity: 0.77899507171971893
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 82.2499
  max_constraint_violation: 6.06261e-06
  feasible: true
  evaluations: 494
  seconds: 0.119441
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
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
  constraint.periodicity: -4.12579e-06
  constraint.eigenvalue: -0.528758
  constraint.phase_velocity: -13.9883
  constraint.torque_q31: -0.997945
  constraint.torque_q32: -0.991972
  constraint.torque_q41: -0.998962
  constraint.torque_q42: -0.98109
  constraint.normal_force: 6.06261e-06
  constraint.friction+: -0.0075084
  constraint.friction-: -0.172046
  constraint.torso: -0.904689
  constraint.clearance: 9.08361e-08
  constraint.corner_previous_front: -0.250466
  constraint.corner_current_front: -3.37465
  constraint.clearance_mid: -3.52549
  constraint.swing_descent: -4.25468
  constraint.impact_friction+: -0.742198
  constraint.impact_friction-: -0.223598
  constraint.liftoff: -0.356783
  constraint.speed_min: -1.70638
