format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.44431221361143458
  theta_minus: 0.46241420241470049
bezier:
  degree: 5
  coefficients:
    q31: [-1.2331504270792337, -2.179454350877764, -0.70900463995216856, 1.0032208017916568, 0.56169315895814653, 0.20398553985988294]
    q32: [0.20398553985988294, -0.46805715047624646, 0.66246446478719068, -1.2545574821745125, -1.375452991403445, -1.2331504270792337]
    q41: [1.0997516483407677, 1.6787394258218793, 0, 0, 3.4813054132151744e-18, 0.03893254651480442]
    q42: [0.03893254651480442, 0.14183209513523798, 1.8, 1.6159679304277221, 1.7984966943313336, 1.0997516483407677]
properties:
  dtheta_plus: 0.72186198168816551
  step_length: 0.65000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.3529114124951698
  speed: 0.48044535214704659
  max_abs_torque: 99.77347794112444
  min_normal_force_mg: 0.72214741592000453
  max_friction_ratio: 0.41892607364586232
  swing_clearance_mid: 0.19997109718038872
  cost_of_transport: 0.59389307913621148
  torque_cost: 5591.2839216088887
  zero_dynamics_eigenvalue: 0.37174947676606435
  impact_friction_ratio: 0.047839018751530224
  liftoff_velocity: 0.088521056404206128
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5591.28
  max_constraint_violation: 3.73121e-06
  feasible: true
  evaluations: 3904
  seconds: 1.00693
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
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
  constraint.periodicity: -3.73121e-06
  constraint.eigenvalue: -0.528251
  constraint.phase_velocity: -3.40644
  constraint.torque_q31: -0.832293
  constraint.torque_q32: -0.886415
  constraint.torque_q41: -0.565058
  constraint.torque_q42: -0.984243
  constraint.normal_force: -0.522147
  constraint.friction+: -0.134792
  constraint.friction-: -0.122035
  constraint.torso: 1.05999e-07
  constraint.contact_pull: -0.162837
  constraint.reach: -0.385922
  constraint.clearance: -5.70865e-09
  constraint.corner_current_back: -3.67926
  constraint.corner_target_near: -2.63185
  constraint.clearance_mid: -2.99942
  constraint.swing_descent: -14.9079
  constraint.touchdown_forward: -3.54653e-09
  constraint.impact_friction+: -0.451644
  constraint.impact_friction-: -0.547213
  constraint.liftoff: -0.0825698
  constraint.speed_min: -0.601562
