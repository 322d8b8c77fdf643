format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14890224798838142
  theta_minus: 0.44823051371774114
bezier:
  degree: 5
  coefficients:
    q31: [-0.15138393296727337, 0.066483992326657915, 0.078961189948623084, 0.16583001221130783, 0.19539359678358154, 0.21368923829736153]
    q32: [0.21368923829736153, 0.097939248469275764, -0.39193244555927242, -0.77294838395783705, -0.45431566716962218, -0.15138393296727337]
    q41: [0.12896954330334559, -0.059573458209597252, 1.0010331728445045e-17, 2.3712372287725412e-17, 0.31402276249300565, 0.59308872418632097]
    q42: [0.59308872418632097, 1.0113340660061563, 1.8, 1.8, 0.99514925897552287, 0.12896954330334559]
properties:
  dtheta_plus: 0.99043613720701718
  step_length: 0.45000000000000007
  step_height: -0.10000000000000001
  step_duration: 0.6078306758552614
  speed: 0.74033775831865967
  max_abs_torque: 16.021175609518579
  min_normal_force_mg: 0.19049822447764708
  max_friction_ratio: 0.35453592292157465
  swing_clearance_mid: 0.22357253560035756
  cost_of_transport: 0.16069852474850607
  torque_cost: 83.853345913705908
  zero_dynamics_eigenvalue: 0.36251112964675369
  impact_friction_ratio: 0.23827837972183885
  liftoff_velocity: 0.76783202844986276
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 83.8528
  max_constraint_violation: 9.79451e-06
  feasible: true
  evaluations: 578
  seconds: 0.136763
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.1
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
  constraint.periodicity: -9.79451e-06
  constraint.eigenvalue: -0.537489
  constraint.phase_velocity: -11.4566
  constraint.torque_q31: -0.998242
  constraint.torque_q32: -0.992032
  constraint.torque_q41: -0.996406
  constraint.torque_q42: -0.988592
  constraint.normal_force: 8.23923e-06
  constraint.friction+: -0.0429942
  constraint.friction-: -0.153787
  constraint.torso: -0.896662
  constraint.clearance: -5.41695e-07
  constraint.corner_previous_front: -0.240397
  constraint.corner_current_front: -3.29997
  constraint.clearance_mid: -3.47145
  constraint.swing_descent: -4.95434
  constraint.impact_friction+: -0.718172
  constraint.impact_friction-: -0.254594
  constraint.liftoff: -0.376376
