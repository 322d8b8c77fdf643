format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36998596339044787
  theta_minus: 0.2075821919403873
bezier:
  degree: 5
  coefficients:
    q31: [-1.2628665945252222, -1.9942164264499613, -0.74831482022949625, -0.46609966630300725, 0.29587101380343866, -0.29553194692719975]
    q32: [-0.29553194692719975, -1.1340021496799233, 1.4999999999843834, -1.094530426205653, -1.4999999999748292, -1.2628665945252222]
    q41: [1.2000012, 1.4979356540742574, 1.0515080126061171e-11, 1.8, 4.9394637685606924e-12, 0.42046821546562513]
    q42: [0.42046821546562513, 0.95397089166978533, 1.7999999999951772, 1.7999999999966159, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.29981612450672085
  step_length: 0.40000000000000002
  step_height: 0.14999999999999999
  step_duration: 482269.92802352458
  speed: 8.2941103468613634e-07
  max_abs_torque: 81.855419785560258
  min_normal_force_mg: 0.60753278185223336
  max_friction_ratio: 0.47327377905855278
  swing_clearance_mid: 0.28731135204849789
  cost_of_transport: 0.99486068853540055
  torque_cost: 4708319601.3989439
  zero_dynamics_eigenvalue: 0.40687953071959665
  impact_friction_ratio: 0.29256838584570816
  liftoff_velocity: 0.074662413407032502
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 16568.7
  max_constraint_violation: 0.394786
  feasible: false
  evaluations: 769
  seconds: 0.133596
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -0.394786
  constraint.eigenvalue: -0.49312
  constraint.phase_velocity: 3.78213e-05
  constraint.torque_q31: -0.434088
  constraint.torque_q32: -0.628949
  constraint.torque_q41: -0.216358
  constraint.torque_q42: -0.947835
  constraint.normal_force: -0.211651
  constraint.friction+: 0.0313701
  constraint.friction-: 0.00479269
  constraint.torso: 0.00327054
  constraint.reach: 9.56806e-07
  constraint.clearance: 0.0382376
  constraint.corner_current_back: -3.89874
  constraint.corner_target_near: -1.89491
  constraint.clearance_mid: -4.74623
  constraint.swing_descent: -23.4899
  constraint.impact_friction+: -0.199086
  constraint.impact_friction-: -0.760681
  constraint.liftoff: -0.185981
  constraint.speed_min: -0.0091872
