format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16858241876576663
  theta_minus: 0.48935706951326174
bezier:
  degree: 5
  coefficients:
    q31: [-0.16659515767477706, 0.062430848064003702, 0.062573841001370395, 0.11951365145132492, 0.25668771525287137, 0.31931884219571072]
    q32: [0.31931884219571072, 0.19345069328751338, -0.36092558795707269, -0.86821909064072122, -0.53576158825183451, -0.16659515767477706]
    q41: [0.11907279147514951, -0.06775921829597803, 0, 0, 0.20489510194976474, 0.46312376829223073]
    q42: [0.46312376829223073, 0.91825222476008894, 1.8, 1.8, 1.1142989594485129, 0.11907279147514951]
properties:
  dtheta_plus: 1.0770134149126995
  step_length: 0.5
  step_height: -0.10000000000000001
  step_duration: 0.62425475604644265
  speed: 0.80095505105419096
  max_abs_torque: 24.139555667510894
  min_normal_force_mg: 0.19925198813668984
  max_friction_ratio: 0.36799799298764879
  swing_clearance_mid: 0.22514929743041562
  cost_of_transport: 0.1797557813679205
  torque_cost: 100.69524521790734
  zero_dynamics_eigenvalue: 0.37383877456288739
  impact_friction_ratio: 0.24702400008756872
  liftoff_velocity: 0.77461783910400805
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 100.695
  max_constraint_violation: 5.61122e-06
  feasible: true
  evaluations: 646
  seconds: 0.102019
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -4.37943e-06
  constraint.eigenvalue: -0.526161
  constraint.phase_velocity: -12.9211
  constraint.torque_q31: -0.997733
  constraint.torque_q32: -0.989995
  constraint.torque_q41: -0.998474
  constraint.torque_q42: -0.974101
  constraint.normal_force: 5.61122e-06
  constraint.friction+: -0.0317189
  constraint.friction-: -0.162599
  constraint.torso: -0.897461
  constraint.reach: -0.4
  constraint.clearance: 9.03726e-08
  constraint.corner_previous_front: -0.218865
  constraint.corner_current_front: -3.47571
  constraint.clearance_mid: -3.50299
  constraint.swing_descent: -4.10423
  constraint.impact_friction+: -0.725225
  constraint.impact_friction-: -0.245594
  constraint.liftoff: -0.351648
  constraint.speed_min: -1.66986
