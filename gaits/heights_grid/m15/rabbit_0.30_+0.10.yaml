format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26750187253731728
  theta_minus: 0.15033863738214046
bezier:
  degree: 5
  coefficients:
    q31: [-1.1470399483474982, -1.7916294540343913, -0.50675258883493557, -0.40643028225234445, -0.0015054239474824138, -0.4429649233287648]
    q32: [-0.4429649233287648, -1.2744738409320582, 1.3603210929521847, -1.5, -1.5, -1.1470399483474982]
    q41: [1.0410094402417209, 1.3788882839405288, 1.3552527156068805e-20, 0.15772617677111872, 0, 0.46854041004316949]
    q42: [0.46854041004316949, 1.2145056392555236, 1.8, 1.8, 1.8, 1.0410094402417209]
properties:
  dtheta_plus: 0.2656896303850983
  step_length: 0.30000000000000004
  step_height: 0.10000000000000001
  step_duration: 1.000002194780867
  speed: 0.29999934156718505
  max_abs_torque: 104.53381696491213
  min_normal_force_mg: 0.93572582984135888
  max_friction_ratio: 0.22537985897287638
  swing_clearance_mid: 0.37062031110399862
  cost_of_transport: 1.36588120117464
  torque_cost: 15745.604401742237
  zero_dynamics_eigenvalue: 0.48431821307587308
  impact_friction_ratio: 0.24675418893425591
  liftoff_velocity: 0.09769203825554712
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height 0.1 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 15745.5
  max_constraint_violation: 8.808e-06
  feasible: true
  evaluations: 3858
  seconds: 0.628855
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.1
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
  constraint.periodicity: 1.822e-06
  constraint.eigenvalue: -0.415682
  constraint.phase_velocity: -0.764768
  constraint.torque_q31: -0.747923
  constraint.torque_q32: -0.92831
  constraint.torque_q41: -0.514711
  constraint.torque_q42: -0.987779
  constraint.normal_force: -0.735726
  constraint.friction+: -0.387385
  constraint.friction-: -0.474476
  constraint.torso: -0.010908
  constraint.reach: -0.215492
  constraint.clearance: 4.51135e-07
  constraint.corner_current_back: -4.78053
  constraint.corner_target_near: -1.77386
  constraint.clearance_mid: -6.41241
  constraint.swing_descent: -28.5377
  constraint.impact_friction+: -0.245871
  constraint.impact_friction-: -0.725008
  constraint.liftoff: -0.221557
  constraint.speed_min: 8.808e-06
