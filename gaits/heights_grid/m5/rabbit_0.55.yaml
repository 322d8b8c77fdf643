format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33924861081011692
  theta_minus: 0.36616509719949553
bezier:
  degree: 5
  coefficients:
    q31: [-0.79983437809426372, -0.90561905587927383, -0.37931026130366402, 0.23111242283672881, -0.093318576717235077, 0.036399475973455275]
    q32: [0.036399475973455275, -0.077516821749618076, -0.16601933856001136, -0.031550164931923759, -1.0780700388020641, -0.79983437809426372]
    q41: [0.28179986309586669, 0.44163536499475609, 1.0164395367051604e-20, 2.8799120206646212e-20, 0, 0.020159570979653572]
    q42: [0.020159570979653572, 0.15541171000508336, 1.5269976565306784, 0.64300471966918227, 1.1425994924749121, 0.28179986309586669]
properties:
  dtheta_plus: 0.91447773008399391
  step_length: 0.54999999999999993
  step_duration: 1.0927865737543525
  speed: 0.50330047349541684
  max_abs_torque: 40.189730857622777
  min_normal_force_mg: 0.52135664678952931
  max_friction_ratio: 0.49999987801251117
  swing_clearance_mid: 0.12866609277126134
  cost_of_transport: 0.13639490621128775
  torque_cost: 560.99140118528658
  zero_dynamics_eigenvalue: 0.54504642746143805
  impact_friction_ratio: 0.48018984474028581
  liftoff_velocity: 0.41346651735839635
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 560.989
  max_constraint_violation: 2.61306e-06
  feasible: true
  evaluations: 3060
  seconds: 0.721099
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.61306e-06
  constraint.eigenvalue: -0.354954
  constraint.phase_velocity: -3.26334
  constraint.torque_q31: -0.951818
  constraint.torque_q32: -0.928212
  constraint.torque_q41: -0.995058
  constraint.torque_q42: -0.98499
  constraint.normal_force: -0.321355
  constraint.friction+: 2.05481e-07
  constraint.friction-: -0.299083
  constraint.torso: -0.377069
  constraint.clearance: -0.0112067
  constraint.clearance_mid: -1.57332
  constraint.swing_descent: -2.28269
  constraint.impact_friction+: -0.883598
  constraint.impact_friction-: -0.017858
  constraint.liftoff: -0.272379
  constraint.speed_min: -0.677693
