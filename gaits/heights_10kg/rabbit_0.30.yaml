format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17285692844141162
  theta_minus: 0.20671292002575481
bezier:
  degree: 5
  coefficients:
    q31: [-0.31795869956720635, -0.079205313134295768, -0.0045037507245938632, 0.038143997850307462, 0.074217709995025541, 0.12185038141176005]
    q32: [0.12185038141176005, 0.10348493882541193, -0.36437339215566672, -0.81845043191614686, -0.70220525976938997, -0.31795869956720635]
    q41: [0.27528859651460985, -0.0036866816015851955, 4.0709144598870522e-17, 6.9033714596817512e-17, 6.8990304158270729e-18, 0.15481013149100989]
    q42: [0.15481013149100989, 0.3642410611906523, 1.799999999999998, 1.8, 1.1936289848088522, 0.27528859651460985]
properties:
  dtheta_plus: 0.80523829287429438
  step_length: 0.29999999999999999
  step_duration: 0.75497729857084472
  speed: 0.39736294133332661
  max_abs_torque: 17.833199498783941
  min_normal_force_mg: 0.75429846469863426
  max_friction_ratio: 0.3109428748238991
  swing_clearance_mid: 0.19937167416450516
  cost_of_transport: 0.17448227473063679
  torque_cost: 119.52974880763838
  zero_dynamics_eigenvalue: 0.70497343441401272
  impact_friction_ratio: 0.29265253554011267
  liftoff_velocity: 0.44638454006022926
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 119.53
  max_constraint_violation: 3.85815e-07
  feasible: true
  evaluations: 516
  seconds: 0.139088
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 3.20658e-07
  constraint.eigenvalue: -0.195027
  constraint.phase_velocity: -2.1152
  constraint.torque_q31: -0.99431
  constraint.torque_q32: -0.997501
  constraint.torque_q41: -0.99813
  constraint.torque_q42: -0.985866
  constraint.normal_force: -0.554299
  constraint.friction+: -0.168698
  constraint.friction-: -0.327708
  constraint.torso: -0.953163
  constraint.clearance: 3.85815e-07
  constraint.clearance_mid: -2.98743
  constraint.swing_descent: -5.56767
  constraint.impact_friction+: -0.760745
  constraint.impact_friction-: -0.199001
  constraint.liftoff: -0.422276
