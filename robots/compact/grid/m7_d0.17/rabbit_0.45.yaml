format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35218462581860066
  theta_minus: 0.35207634916890396
bezier:
  degree: 5
  coefficients:
    q31: [-0.70736752976456529, -0.60111987485167084, -0.13434471532772221, -0.24281550439300181, -0.41877237618045893, -0.0035784180950727551]
    q32: [-0.0035784180950727551, 0.30804250951965834, 0.81226348366290591, -1.2487735246373097, -1.1802092495424625, -0.70736752976456529]
    q41: [0.18467812503759398, 0.31546145855315849, 2.4208257811988129e-16, 1.5682162580697836e-16, 0.49332301542563195, 0.18554259229907413]
    q42: [0.18554259229907413, -0.12160216766683044, 9.2322981963921148e-17, 1.5131622477388846, 0.95393764630020406, 0.18467812503759398]
properties:
  dtheta_plus: 1.4376770349129879
  step_length: 0.45333333333333331
  step_duration: 0.85012474417854367
  speed: 0.53325507396138561
  max_abs_torque: 37.630712978881242
  min_normal_force_mg: 0.76104406800252167
  max_friction_ratio: 0.40732966131922049
  swing_clearance_mid: 0.051109387214521795
  cost_of_transport: 0.15363811092858368
  torque_cost: 396.54898841044059
  zero_dynamics_eigenvalue: 0.62154157620427453
  impact_friction_ratio: 0.35849500815797541
  liftoff_velocity: 0.44684476937114881
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.17 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 396.546
  max_constraint_violation: 4.04608e-06
  feasible: true
  evaluations: 463
  seconds: 0.158952
  nlopt_status: 3
  settings.step_length: 0.453333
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
  constraint.periodicity: -4.04608e-06
  constraint.eigenvalue: -0.278458
  constraint.phase_velocity: -4.74485
  constraint.torque_q31: -0.937063
  constraint.torque_q32: -0.985305
  constraint.torque_q41: -0.993227
  constraint.torque_q42: -0.996964
  constraint.normal_force: -0.561042
  constraint.friction+: -0.14663
  constraint.friction-: -0.360437
  constraint.clearance: 8.32367e-07
  constraint.clearance_mid: -0.24657
  constraint.swing_descent: -1.84389
  constraint.impact_friction+: -0.902268
  constraint.impact_friction-: -0.227338
  constraint.liftoff: -0.201866
