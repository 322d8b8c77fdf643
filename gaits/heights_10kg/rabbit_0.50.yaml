format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30494236187120688
  theta_minus: 0.3338318604543794
bezier:
  degree: 5
  coefficients:
    q31: [-0.64603018218203601, -0.5977711906593014, -0.27890147777458213, 0.21487311778131216, -0.039043379250373454, 0.11881504666649695]
    q32: [0.11881504666649695, 0.079887593114521371, 0.21159847999614981, -0.26945372468797524, -1.027970954240387, -0.64603018218203601]
    q41: [0.277158476849653, 0.27027870468836734, 0, 0, 0, 0.025016463803759652]
    q42: [0.025016463803759652, 0.15147748591156115, 0.3151990533363625, 1.1372217120613695, 1.242351874516946, 0.277158476849653]
properties:
  dtheta_plus: 0.91346759868151484
  step_length: 0.5
  step_duration: 1.0714702230962019
  speed: 0.46664852575665794
  max_abs_torque: 42.043609118371123
  min_normal_force_mg: 0.60641135844144367
  max_friction_ratio: 0.49997647062809364
  swing_clearance_mid: 0.075474450979188035
  cost_of_transport: 0.14998653762419212
  torque_cost: 448.14821490391512
  zero_dynamics_eigenvalue: 0.58629196257544114
  impact_friction_ratio: 0.41743874475896736
  liftoff_velocity: 0.42515062384198099
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 448.146
  max_constraint_violation: 3.38555e-06
  feasible: true
  evaluations: 1836
  seconds: 0.528678
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -3.38555e-06
  constraint.eigenvalue: -0.313708
  constraint.phase_velocity: -2.50181
  constraint.torque_q31: -0.965551
  constraint.torque_q32: -0.921436
  constraint.torque_q41: -0.991089
  constraint.torque_q42: -0.980261
  constraint.normal_force: -0.406409
  constraint.friction+: -1.35008e-05
  constraint.friction-: -0.348202
  constraint.torso: -0.615837
  constraint.clearance: -0.049072
  constraint.clearance_mid: -0.509489
  constraint.swing_descent: -2.94454
  constraint.impact_friction+: -0.846634
  constraint.impact_friction-: -0.0761895
  constraint.liftoff: -0.289681
