format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.61778845852226061
  theta_minus: 0.24014322707672503
bezier:
  degree: 5
  coefficients:
    q31: [-1.4347338672895387, -2.5386977632196794, -0.33150336838970446, 0.0498556930939036, 0.31085303913631929, -0.11986536688604435]
    q32: [-0.11986536688604435, -0.98587816756163005, 1.2666321964273251, -1.5, -1.5, -1.4347338672895387]
    q41: [0.97131239498515387, 1.5276496829465027, 0, 2.4783733726732593e-08, 1.1500266225428213e-09, 0.057438765376136638]
    q42: [0.057438765376136638, 0.1968510201748882, 1.7999999997056777, 1.6850453974049262, 1.6639225916276679, 0.97131239498515387]
properties:
  dtheta_plus: 0
  step_length: 0.60000000000000009
  step_height: 0.20000000000000001
  step_duration: 857931.68559898611
  speed: 6.9935638241533804e-07
  max_abs_torque: 75.451827230011702
  min_normal_force_mg: 0.75517516380561867
  max_friction_ratio: 0.44471997654509049
  swing_clearance_mid: 0.20808824529802103
  cost_of_transport: 0.71387937382370359
  torque_cost: 3442174626.8383636
  zero_dynamics_eigenvalue: 0.38383573955054551
  impact_friction_ratio: 0.16839812361762074
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.12149e+08
  max_constraint_violation: 6.68641
  feasible: false
  evaluations: 677
  seconds: 0.12355
  nlopt_status: 3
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
  constraint.periodicity: -0.734793
  constraint.eigenvalue: -0.516164
  constraint.phase_velocity: 6.68641
  constraint.torque_q31: 0.740558
  constraint.torque_q32: -0.62671
  constraint.torque_q41: -0.353945
  constraint.torque_q42: -0.969463
  constraint.normal_force: -0.0792972
  constraint.friction+: 0.061152
  constraint.friction-: 0.0918036
  constraint.torso: 0.118893
  constraint.clearance: 0.210073
  constraint.corner_current_back: -4.01047
  constraint.corner_target_near: -0.864101
  constraint.clearance_mid: -3.16176
  constraint.swing_descent: -14.07
  constraint.impact_friction+: -0.659118
  constraint.impact_friction-: -0.326998
  constraint.liftoff: -0.0970106
  constraint.speed_min: 0.999992
