format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38375525677802458
  theta_minus: 0.2935813051929384
bezier:
  degree: 5
  coefficients:
    q31: [-1.1855858953062712, -1.800835359579696, -0.65719226873791603, 0.33776684438911303, 0.19119043590397455, -0.084843664297234112]
    q32: [-0.084843664297234112, -0.62969800335533188, 1.4208119447692504, -1.2955735320846091, -1.5, -1.1855858953062712]
    q41: [0.91631318016763097, 1.1903807555153709, 2.0083945272787512e-21, 0, 0, 0.069501842091482677]
    q42: [0.069501842091482677, 0.20252558499846374, 1.8, 1.6864478155601619, 1.8, 0.91631318016763097]
properties:
  dtheta_plus: 0.54848286870789098
  step_length: 0.5
  step_height: 0.10000000000000001
  step_duration: 1.5051270056423534
  speed: 0.33219787973082815
  max_abs_torque: 111.52966885306756
  min_normal_force_mg: 1.2415880909105466
  max_friction_ratio: 0.3611536282315515
  swing_clearance_mid: 0.30382683930677978
  cost_of_transport: 0.68335879912006614
  torque_cost: 8460.1799886019071
  zero_dynamics_eigenvalue: 0.50914777011585821
  impact_friction_ratio: 0.027413421657682794
  liftoff_velocity: 0.099249198664445343
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8460.18
  max_constraint_violation: 1.77305e-06
  feasible: true
  evaluations: 3268
  seconds: 0.527484
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.77305e-06
  constraint.eigenvalue: -0.390852
  constraint.phase_velocity: -0.463407
  constraint.torque_q31: -0.722407
  constraint.torque_q32: -0.790952
  constraint.torque_q41: -0.44716
  constraint.torque_q42: -0.970691
  constraint.normal_force: -1.04159
  constraint.friction+: -0.381967
  constraint.friction-: -0.283513
  constraint.torso: -2.3076e-12
  constraint.contact_pull: -0.89274
  constraint.reach: -0.4
  constraint.clearance: 7.82985e-13
  constraint.corner_current_back: -4.31997
  constraint.corner_target_near: -1.49349
  constraint.clearance_mid: -5.07654
  constraint.swing_descent: -17.0274
  constraint.touchdown_forward: -0.291297
  constraint.impact_friction+: -0.472409
  constraint.impact_friction-: -0.527215
  constraint.liftoff: -0.133234
  constraint.speed_min: -0.107366
