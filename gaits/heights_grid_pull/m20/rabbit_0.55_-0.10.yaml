format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25638903051781764
  theta_minus: 0.47569000685196627
bezier:
  degree: 5
  coefficients:
    q31: [-0.12783922769007677, -0.037420639446793982, -0.21775756104626209, 0.49525642043030577, 0.17194813403843945, 0.28109877647454229]
    q32: [0.28109877647454229, 0.2801629119658024, -0.7121576170756363, -0.75408839060297106, -0.26306975397175225, -0.12783922769007677]
    q41: [0.0046350781854421546, -0.017724291167788453, 2.3293406049493259e-20, 1.1227421715855751e-18, 0.53939705551142947, 0.65091714459577199]
    q42: [0.65091714459577199, 0.73489792939229148, 1.5424042276563179, 1.7151006372070858, 0, 0.0046350781854421546]
properties:
  dtheta_plus: 0.90201164638094411
  step_length: 0.55000000000000004
  step_height: -0.10000000000000001
  step_duration: 1.4640699269861823
  speed: 0.37566511671487318
  max_abs_torque: 63.749023042374041
  min_normal_force_mg: 1.171244040551239
  max_friction_ratio: 0.49999996978157418
  swing_clearance_mid: 0.1252618359131914
  cost_of_transport: 0.24550210544260545
  torque_cost: 1933.7372483509344
  zero_dynamics_eigenvalue: 0.47060945551200267
  impact_friction_ratio: 0.24659506507463949
  liftoff_velocity: 0.47339572090513393
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1933.73
  max_constraint_violation: 3.20151e-06
  feasible: true
  evaluations: 4709
  seconds: 0.757537
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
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
  constraint.periodicity: -2.33184e-06
  constraint.eigenvalue: -0.429391
  constraint.phase_velocity: -0.000121281
  constraint.torque_q31: -0.904258
  constraint.torque_q32: -0.982549
  constraint.torque_q41: -0.819865
  constraint.torque_q42: -0.965138
  constraint.normal_force: -0.9714
  constraint.friction+: 2.4379e-07
  constraint.friction-: -0.439264
  constraint.torso: -0.766127
  constraint.contact_pull: 3.20151e-06
  constraint.reach: -0.4
  constraint.clearance: 9.59721e-09
  constraint.corner_previous_front: 2.35899e-08
  constraint.corner_current_front: -2.15645
  constraint.clearance_mid: -1.50524
  constraint.swing_descent: -4.98658
  constraint.touchdown_forward: 1.30717e-07
  constraint.impact_friction+: -0.724881
  constraint.impact_friction-: -0.246035
  constraint.liftoff: -0.274921
  constraint.speed_min: -0.252246
