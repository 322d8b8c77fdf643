format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39102654341785487
  theta_minus: 0.38257867844146748
bezier:
  degree: 5
  coefficients:
    q31: [-0.78589775082076829, -0.69303302894255092, -0.19339915789862558, -0.31338501001948349, -0.55564808002181132, -0.047194824886141074]
    q32: [-0.047194824886141074, 0.37325925199617555, 0.80980240786588009, -1.4471337710145444, -1.2591145390264622, -0.78589775082076829]
    q41: [0.18430501535454019, 0.39020235791197055, 1.3759874204111758e-16, 0, 0.67362702530758112, 0.2482298341711752]
    q42: [0.2482298341711752, -0.22367943702306195, 1.5237255835822908e-17, 1.6662711719640937, 0.87318422249276273, 0.18430501535454019]
properties:
  dtheta_plus: 1.6599550045906373
  step_length: 0.49499999999999988
  step_duration: 0.80536802020303377
  speed: 0.61462584505802709
  max_abs_torque: 42.69611225028774
  min_normal_force_mg: 0.81379681553555971
  max_friction_ratio: 0.38948621295054675
  swing_clearance_mid: 0.051435024900829185
  cost_of_transport: 0.18073268921250008
  torque_cost: 465.67224169690729
  zero_dynamics_eigenvalue: 0.64763356807700512
  impact_friction_ratio: 0.39499675435261139
  liftoff_velocity: 0.45831238699422649
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.17 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 465.67
  max_constraint_violation: 3.93703e-06
  feasible: true
  evaluations: 495
  seconds: 0.156942
  nlopt_status: 3
  settings.step_length: 0.495
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.93703e-06
  constraint.eigenvalue: -0.252366
  constraint.phase_velocity: -7.09599
  constraint.torque_q31: -0.918979
  constraint.torque_q32: -0.986393
  constraint.torque_q41: -0.980936
  constraint.torque_q42: -0.995886
  constraint.normal_force: -0.613795
  constraint.friction+: -0.171315
  constraint.friction-: -0.257411
  constraint.clearance: 4.62433e-07
  constraint.clearance_mid: -0.254513
  constraint.swing_descent: -1.75559
  constraint.impact_friction+: -0.925419
  constraint.impact_friction-: -0.190668
  constraint.liftoff: -0.183217
