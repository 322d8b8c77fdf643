format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42402734619968074
  theta_minus: 0.41947511165566936
bezier:
  degree: 5
  coefficients:
    q31: [-0.87714719634261251, -0.8151326769301559, -0.16590864253307788, -0.18181273623265234, -0.61489731173533813, -0.050156939892590791]
    q32: [-0.050156939892590791, 0.40870952764018337, 0.77419716488347268, -0.89316237255158015, -1.4030424530376886, -0.87714719634261251]
    q41: [0.22962188379876272, 0.4710947615833635, 1.2705494208814505e-21, 0, 0.6752275321459239, 0.26264628660941941]
    q42: [0.26264628660941941, -0.36998750459417123, 0.64946262436092628, 1.156201512350693, 1.0597338399678968, 0.22962188379876272]
properties:
  dtheta_plus: 1.4120617499812784
  step_length: 0.65000000000000013
  step_duration: 1.0195922584873105
  speed: 0.63750974430146656
  max_abs_torque: 94.983408069814502
  min_normal_force_mg: 0.87805668506609702
  max_friction_ratio: 0.44750023098244746
  swing_clearance_mid: 0.09779389563967944
  cost_of_transport: 0.33028122553924422
  torque_cost: 1694.3234443747183
  zero_dynamics_eigenvalue: 0.61529713675431352
  impact_friction_ratio: 0.4999982986752875
  liftoff_velocity: 0.47141768997983929
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1694.31
  max_constraint_violation: 5.5754e-06
  feasible: true
  evaluations: 3111
  seconds: 0.51329
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -5.5754e-06
  constraint.eigenvalue: -0.284703
  constraint.phase_velocity: -4.43147
  constraint.torque_q31: -0.599024
  constraint.torque_q32: -0.776182
  constraint.torque_q41: -0.940717
  constraint.torque_q42: -0.964983
  constraint.normal_force: -0.678052
  constraint.friction+: -0.0460979
  constraint.friction-: -0.242756
  constraint.torso: -0.34033
  constraint.clearance: -0.000863335
  constraint.clearance_mid: -0.955878
  constraint.swing_descent: -1.58592
  constraint.impact_friction+: -0.894426
  constraint.impact_friction-: -1.52171e-06
  constraint.liftoff: -0.191625
  constraint.speed_min: -1.12509
