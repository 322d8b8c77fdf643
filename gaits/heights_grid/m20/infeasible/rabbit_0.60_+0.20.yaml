format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.62976901138269337
  theta_minus: 0.2235467779536805
bezier:
  degree: 5
  coefficients:
    q31: [-1.3768560165671389, -2.1937664942394299, -0.8072422314372476, -0.22635650490528522, -0.23999957594146273, -0.082342229916927523]
    q32: [-0.082342229916927523, -0.053372871730518037, 0.7125877378471055, -1.448008658043674, -1.5, -1.3768560165671389]
    q41: [0.91537500446891074, 1.471037857632246, 0, 3.4137317278526425e-10, 0.79363718110145898, 0.032979009841235717]
    q42: [0.032979009841235717, -1.0508735806265395, 1.7999999998357714, 1.7999999998053973, 1.7999999991185678, 0.91537500446891074]
properties:
  dtheta_plus: 0
  step_length: 0.59999999999999998
  step_height: 0.20000000000000001
  step_duration: 853315.7893363781
  speed: 7.0313945610524646e-07
  max_abs_torque: 84.804390835015838
  min_normal_force_mg: 1.1569400036315767
  max_friction_ratio: 0.40537106462162015
  swing_clearance_mid: 0.19583555794810134
  cost_of_transport: 0.61883886487295303
  torque_cost: 3823910268.1685138
  zero_dynamics_eigenvalue: 0.43104316834829254
  impact_friction_ratio: 0.40437860335866538
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7.26135e+08
  max_constraint_violation: 12.1797
  feasible: false
  evaluations: 1238
  seconds: 0.222076
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
  settings.step_height: 0.2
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
  constraint.periodicity: -0.81211
  constraint.eigenvalue: -0.468957
  constraint.phase_velocity: 12.1797
  constraint.torque_q31: 0.0119038
  constraint.torque_q32: -0.801716
  constraint.torque_q41: -0.33031
  constraint.torque_q42: -0.947287
  constraint.normal_force: -0.896412
  constraint.friction+: -0.421611
  constraint.friction-: 0.170524
  constraint.torso: 0.025526
  constraint.reach: -0.4
  constraint.clearance: 0.20014
  constraint.corner_current_back: -3.95502
  constraint.corner_target_near: 0.0131816
  constraint.clearance_mid: -2.91671
  constraint.swing_descent: -9.72766
  constraint.impact_friction+: -0.838423
  constraint.impact_friction-: -0.0886478
  constraint.liftoff: -0.0811699
  constraint.speed_min: 0.999994
