format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.026160130104130083
  theta_minus: 0.43644616150364013
bezier:
  degree: 5
  coefficients:
    q31: [0.31569318407497132, 0.69621240365570158, -0.065956175915500792, 0.62674534204601051, 0.35679688804521759, 0.23644616150364028]
    q32: [0.23644616150364028, 0.19208403455672021, -0.60153953701052087, 0.15738283024507183, 0.14167136890113075, 0.31569318407497132]
    q41: [0.11629337164179723, -0.48738941258997115, 0.55116223998905334, 0.36985636685719159, 0.89253324283987256, 1.2]
    q42: [1.2, 1.4204738575088169, 1.8, 1.7483886050880351, 1.0244825021155086, 0.11629337164179723]
properties:
  dtheta_plus: 0.70389428500666051
  step_length: 0.29999999999999999
  step_height: -0.20000000000000001
  step_duration: 0.52658278520116997
  speed: 0.56971099023943828
  max_abs_torque: 43.593416636956064
  min_normal_force_mg: 0.19494246494531944
  max_friction_ratio: 0.37998293481088891
  swing_clearance_mid: 0.22634480165196424
  cost_of_transport: 0.60669607639968026
  torque_cost: 763.67197530218527
  zero_dynamics_eigenvalue: 0.27220851156072345
  impact_friction_ratio: 0.14650399384806731
  liftoff_velocity: 0.63403478760761622
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 763.67
  max_constraint_violation: 9.53336e-06
  feasible: true
  evaluations: 5043
  seconds: 0.851294
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.2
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
  constraint.periodicity: 6.01262e-06
  constraint.eigenvalue: -0.627791
  constraint.phase_velocity: -5.4887
  constraint.torque_q31: -0.979043
  constraint.torque_q32: -0.97197
  constraint.torque_q41: -0.915539
  constraint.torque_q42: -0.949114
  constraint.normal_force: 9.53336e-06
  constraint.friction+: -0.0428873
  constraint.friction-: -0.0578648
  constraint.torso: -0.268207
  constraint.reach: -0.4
  constraint.clearance: -3.41003e-06
  constraint.corner_previous_front: -0.0321209
  constraint.corner_current_front: -2.23584
  constraint.clearance_mid: -3.5269
  constraint.swing_descent: -10.3754
  constraint.impact_friction+: -0.639676
  constraint.impact_friction-: -0.349762
  constraint.liftoff: -0.332758
  constraint.speed_min: -0.89903
