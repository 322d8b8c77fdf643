format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27094514865357561
  theta_minus: 0.57622501205589616
bezier:
  degree: 5
  coefficients:
    q31: [0.020348683423991099, 0.12594368304438719, 0.063506679126563825, 0.38904611594864014, 0.75316353057666674, 0.86355861773925602]
    q32: [0.86355861773925602, 0.80399966247767218, -0.4393005188537521, -1.2365309303832219, -0.072015864040890346, 0.020348683423991099]
    q41: [0.0003190893202343469, -0.080485410243323202, 1.5246593050577406e-20, 0, 3.4516592600612739e-19, 0.00823954210864806]
    q42: [0.00823954210864806, 0.16286888319188869, 1.8, 1.8, 0, 0.0003190893202343469]
properties:
  dtheta_plus: 1.0639031709880371
  step_length: 0.65000000000000013
  step_height: -0.10000000000000001
  step_duration: 1.2371722621862369
  speed: 0.52539166926630698
  max_abs_torque: 72.034752741432769
  min_normal_force_mg: 1.0742354957575109
  max_friction_ratio: 0.47244362510065258
  swing_clearance_mid: 0.12019677940143247
  cost_of_transport: 0.28609530007822642
  torque_cost: 1689.1078214325275
  zero_dynamics_eigenvalue: 0.49602294569769734
  impact_friction_ratio: 0.26170134883207991
  liftoff_velocity: 0.5630748123420799
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1689.11
  max_constraint_violation: 2.01508e-06
  feasible: true
  evaluations: 3587
  seconds: 0.862975
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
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
  constraint.periodicity: 1.30835e-08
  constraint.eigenvalue: -0.403977
  constraint.phase_velocity: -1.53978
  constraint.torque_q31: -0.769629
  constraint.torque_q32: -0.931059
  constraint.torque_q41: -0.93403
  constraint.torque_q42: -0.989621
  constraint.normal_force: -0.874982
  constraint.friction+: -0.0356192
  constraint.friction-: -0.390341
  constraint.torso: -0.501794
  constraint.contact_pull: 2.01508e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0691523
  constraint.corner_previous_front: 1.73994e-07
  constraint.corner_current_front: -2.10797
  constraint.clearance_mid: -1.40394
  constraint.swing_descent: -5.22277
  constraint.touchdown_forward: -8.34238e-08
  constraint.impact_friction+: -0.736885
  constraint.impact_friction-: -0.230535
  constraint.liftoff: -0.326067
  constraint.speed_min: -0.751305
