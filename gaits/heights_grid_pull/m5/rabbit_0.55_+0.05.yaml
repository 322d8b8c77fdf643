format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3913051517545556
  theta_minus: 0.3287394876806421
bezier:
  degree: 5
  coefficients:
    q31: [-1.0726802234695376, -1.4085253979140941, -0.74557923248922198, 0.63098668340152964, -0.059375809894539375, -0.067451124007246843]
    q32: [-0.067451124007246843, -0.36614580922689449, -0.61563662806290842, -1.0383667356815622, -1.5, -1.0726802234695376]
    q41: [0.59443313309329993, 0.81758686457338214, 0, 0, 4.87890977618477e-19, 0.024064213039113842]
    q42: [0.024064213039113842, 0.14674158345315699, 1.7677909710577087, 0.90545906720805236, 1.3281763676954581, 0.59443313309329993]
properties:
  dtheta_plus: 0.77533897144228825
  step_length: 0.54999999999999993
  step_height: 0.050000000000000003
  step_duration: 1.2357767716114882
  speed: 0.44506419980914852
  max_abs_torque: 56.67511305742385
  min_normal_force_mg: 0.72092037797492503
  max_friction_ratio: 0.49999972642517715
  swing_clearance_mid: 0.11615796225061087
  cost_of_transport: 0.27480814148655458
  torque_cost: 1913.4894360034041
  zero_dynamics_eigenvalue: 0.46870861215306148
  impact_friction_ratio: 0.10842640462620567
  liftoff_velocity: 0.28114253436950265
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1913.48
  max_constraint_violation: 6.37037e-06
  feasible: true
  evaluations: 4787
  seconds: 1.11926
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.05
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
  constraint.periodicity: -3.92537e-06
  constraint.eigenvalue: -0.431291
  constraint.phase_velocity: -2.84399
  constraint.torque_q31: -0.857417
  constraint.torque_q32: -0.987572
  constraint.torque_q41: -0.955046
  constraint.torque_q42: -0.990374
  constraint.normal_force: -0.520919
  constraint.friction+: 5.0675e-07
  constraint.friction-: -0.303239
  constraint.torso: -0.0975638
  constraint.contact_pull: 6.37037e-06
  constraint.reach: -0.271437
  constraint.clearance: -2.18172e-07
  constraint.corner_current_back: -1.70902
  constraint.corner_target_near: -2.40259
  constraint.clearance_mid: -1.32316
  constraint.swing_descent: -11.1695
  constraint.touchdown_forward: 6.39316e-07
  constraint.impact_friction+: -0.604881
  constraint.impact_friction-: -0.389292
  constraint.liftoff: -0.23069
  constraint.speed_min: -0.4836
