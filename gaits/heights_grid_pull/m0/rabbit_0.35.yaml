format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21883350511163591
  theta_minus: 0.22404018719472885
bezier:
  degree: 5
  coefficients:
    q31: [-0.341970881476444, -0.27056471530160081, -0.2100280154601509, 0.38901203964128633, 0.14049988849216183, 0.11397493185874466]
    q32: [0.11397493185874466, 0.017028042879625629, -0.47814546694377741, -0.38369823963401928, -0.52962585303876786, -0.341970881476444]
    q41: [0.19193101097733639, 0.082370491492816472, 0, 0, 0.0066198976871137743, 0.16578676891968863]
    q42: [0.16578676891968863, 0.37089860723923601, 1.8, 0.68513959957986581, 0.45843207687783122, 0.19193101097733639]
properties:
  dtheta_plus: 0.69037316231638557
  step_length: 0.34999999999999998
  step_duration: 1.1580154233940918
  speed: 0.30224122488296873
  max_abs_torque: 17.272970795513796
  min_normal_force_mg: 0.67036634841045706
  max_friction_ratio: 0.35615547999712294
  swing_clearance_mid: 0.084081106881001733
  cost_of_transport: 0.096672596172439965
  torque_cost: 417.5438042836937
  zero_dynamics_eigenvalue: 0.72328946133463734
  impact_friction_ratio: 0.12566360148646805
  liftoff_velocity: 0.30999424781651125
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 417.542
  max_constraint_violation: 3.83406e-06
  feasible: true
  evaluations: 694
  seconds: 0.170893
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -1.62666e-06
  constraint.eigenvalue: -0.176711
  constraint.phase_velocity: -0.231971
  constraint.torque_q31: -0.986752
  constraint.torque_q32: -0.994461
  constraint.torque_q41: -0.992882
  constraint.torque_q42: -0.99465
  constraint.normal_force: -0.470365
  constraint.friction+: -0.0964277
  constraint.friction-: -0.300665
  constraint.torso: -0.866788
  constraint.contact_pull: 3.83406e-06
  constraint.reach: -0.4
  constraint.clearance: 1.124e-10
  constraint.clearance_mid: -0.681622
  constraint.swing_descent: -4.23222
  constraint.touchdown_forward: 9.75937e-10
  constraint.impact_friction+: -0.620781
  constraint.impact_friction-: -0.371415
  constraint.liftoff: -0.354807
  constraint.speed_min: -0.00749717
