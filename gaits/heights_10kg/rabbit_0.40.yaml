format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23768706683273005
  theta_minus: 0.26989758582789536
bezier:
  degree: 5
  coefficients:
    q31: [-0.45142755409101015, -0.26387927638705777, -0.10189391796629196, 0.072088556063843623, 0.028644960303427738, 0.1645170211766252]
    q32: [0.1645170211766252, 0.2015969099064007, 0.23401145751689451, -0.75776615355866461, -0.83019927154688233, -0.45142755409101015]
    q41: [0.26212582761440795, 0.098819802981017613, 3.6086973337119826e-18, 2.1174656458784775e-17, 4.9795472678601023e-17, 0.045405982400388116]
    q42: [0.045405982400388116, 0.15132308682487111, 0.34252516338272254, 1.7999999999999998, 1.1513157332681547, 0.26212582761440795]
properties:
  dtheta_plus: 0.92360882363862906
  step_length: 0.39999999999999997
  step_duration: 0.90274253277614902
  speed: 0.44309422174881291
  max_abs_torque: 20.007858610414651
  min_normal_force_mg: 0.89811939030146515
  max_friction_ratio: 0.36450888754658728
  swing_clearance_mid: 0.095390730158337989
  cost_of_transport: 0.14370682324745135
  torque_cost: 193.84129692525568
  zero_dynamics_eigenvalue: 0.67488904775203118
  impact_friction_ratio: 0.36264562744943918
  liftoff_velocity: 0.42259731594983341
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 193.84
  max_constraint_violation: 3.68679e-06
  feasible: true
  evaluations: 716
  seconds: 0.129096
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -3.68679e-06
  constraint.eigenvalue: -0.225111
  constraint.phase_velocity: -2.35718
  constraint.torque_q31: -0.982208
  constraint.torque_q32: -0.986121
  constraint.torque_q41: -0.994755
  constraint.torque_q42: -0.993254
  constraint.normal_force: -0.698117
  constraint.friction+: -0.121686
  constraint.friction-: -0.340298
  constraint.torso: -0.842367
  constraint.clearance: -4.44787e-07
  constraint.clearance_mid: -0.907815
  constraint.swing_descent: -3.36122
  constraint.impact_friction+: -0.810966
  constraint.impact_friction-: -0.129126
  constraint.liftoff: -0.330038
