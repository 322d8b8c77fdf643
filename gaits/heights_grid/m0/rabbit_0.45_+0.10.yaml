format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34828369437373913
  theta_minus: 0.26997773716097595
bezier:
  degree: 5
  coefficients:
    q31: [-1.182894219349917, -1.8061435107144392, -0.77037977385812062, 0.69861237844088486, 0.1867940451446215, -0.23380159017209751]
    q32: [-0.23380159017209751, -0.96072021696496757, 0.24030553984705919, -1.5, -1.5, -1.182894219349917]
    q41: [0.9991220747605285, 1.2690901217150881, 0, 7.9018115462577577e-18, 1.1138483256394049e-19, 0.33745967947431976]
    q42: [0.33745967947431976, 0.82064859136269264, 1.8, 1.7998320603349824, 1.8, 0.9991220747605285]
properties:
  dtheta_plus: 0.53379816907673228
  step_length: 0.45000000000000023
  step_height: 0.10000000000000001
  step_duration: 1.3098509946989287
  speed: 0.34355052736623176
  max_abs_torque: 82.589338787962646
  min_normal_force_mg: 0.56093559332481424
  max_friction_ratio: 0.3475951527419765
  swing_clearance_mid: 0.23396590667748041
  cost_of_transport: 0.579265113338991
  torque_cost: 4063.1122416976564
  zero_dynamics_eigenvalue: 0.40932996526849885
  impact_friction_ratio: 0.13782813250734199
  liftoff_velocity: 0.16801041327113564
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4063.11
  max_constraint_violation: 4.79966e-06
  feasible: true
  evaluations: 4684
  seconds: 0.759733
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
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
  constraint.periodicity: -4.79966e-06
  constraint.eigenvalue: -0.49067
  constraint.phase_velocity: -1.43804
  constraint.torque_q31: -0.881297
  constraint.torque_q32: -0.899447
  constraint.torque_q41: -0.696842
  constraint.torque_q42: -0.984308
  constraint.normal_force: -0.360935
  constraint.friction+: -0.172639
  constraint.friction-: -0.203399
  constraint.torso: 1.65073e-07
  constraint.reach: -2.33425e-08
  constraint.clearance: -5.79263e-08
  constraint.corner_current_back: -4.44129
  constraint.corner_target_near: -3.36597
  constraint.clearance_mid: -3.67932
  constraint.swing_descent: -20.1988
  constraint.impact_friction+: -0.35878
  constraint.impact_friction-: -0.631855
  constraint.liftoff: -0.215396
  constraint.speed_min: -0.145257
