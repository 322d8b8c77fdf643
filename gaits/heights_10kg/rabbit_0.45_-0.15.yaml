format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12292299944546994
  theta_minus: 0.50141307127568235
bezier:
  degree: 5
  coefficients:
    q31: [-0.085674760926324506, 0.13306245718418797, -0.0068700077196358726, 0.27137853657009264, 0.18694539032760293, 0.18847355716188835]
    q32: [0.18847355716188835, 0.082871028693365212, -0.65730294247993271, -0.53825653398704376, -0.37077341954805226, -0.085674760926324506]
    q41: [0.12685076578145937, -0.092572705957943008, 0, 0.12840006089492789, 0.55036701452224346, 0.82722627104733826]
    q42: [0.82722627104733826, 1.189826896573478, 1.8, 1.8, 1.0540561340550167, 0.12685076578145937]
properties:
  dtheta_plus: 0.89098149691135731
  step_length: 0.45000000000000007
  step_height: -0.14999999999999999
  step_duration: 0.62710490448104994
  speed: 0.71758328915062453
  max_abs_torque: 23.133259317592863
  min_normal_force_mg: 0.19585282349602681
  max_friction_ratio: 0.2817246965427691
  swing_clearance_mid: 0.2295149333147026
  cost_of_transport: 0.23414949242650948
  torque_cost: 165.87607799866558
  zero_dynamics_eigenvalue: 0.2912469569122817
  impact_friction_ratio: 0.20187097605702803
  liftoff_velocity: 0.72135837612176512
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 165.875
  max_constraint_violation: 8.28757e-06
  feasible: true
  evaluations: 664
  seconds: 0.138048
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -8.28757e-06
  constraint.eigenvalue: -0.608753
  constraint.phase_velocity: -9.5664
  constraint.torque_q31: -0.997185
  constraint.torque_q32: -0.989015
  constraint.torque_q41: -0.983161
  constraint.torque_q42: -0.976216
  constraint.normal_force: 4.21544e-06
  constraint.friction+: -0.0745531
  constraint.friction-: -0.119328
  constraint.clearance: -1.30185e-07
  constraint.corner_previous_front: -0.0881552
  constraint.corner_current_front: -3.57171
  constraint.clearance_mid: -3.5903
  constraint.swing_descent: -5.99753
  constraint.impact_friction+: -0.687992
  constraint.impact_friction-: -0.292234
  constraint.liftoff: -0.322484
