format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.51171512807559749
  theta_minus: 0.41981770551502867
bezier:
  degree: 5
  coefficients:
    q31: [-1.4530836558650599, -2.1761213969567792, -0.47416111332245564, -0.096114498719649041, -0.11488222791290452, -0.0042555284929526316]
    q32: [-0.0042555284929526316, 0.035260663535296277, 1.4999999999639106, -1.4384435592652067, -1.4999999999989089, -1.4530836558650599]
    q41: [1.1859800348892857, 1.6022842908238646, 0, 0, 1.1319608161972974, 0.15138944732632353]
    q42: [0.15138944732632353, -0.95546675407706627, 1.8, 1.8, 1.8, 1.1859800348892857]
properties:
  dtheta_plus: 0.7626570899996179
  step_length: 0.64999999999999991
  step_height: 0.14999999999999999
  step_duration: 391244.71794427832
  speed: 1.6613642822203517e-06
  max_abs_torque: 147.75069345403472
  min_normal_force_mg: 0.72815892938524351
  max_friction_ratio: 0.42239736525600785
  swing_clearance_mid: 0.28809270459745639
  cost_of_transport: 0.84613468600362018
  torque_cost: 1535866736.037545
  zero_dynamics_eigenvalue: 0.44908443703616013
  impact_friction_ratio: 0.016614314931984907
  liftoff_velocity: 0.039719242644464636
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.16933e+09
  max_constraint_violation: 11.5931
  feasible: false
  evaluations: 1228
  seconds: 0.217344
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.15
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
  constraint.periodicity: -0.0357403
  constraint.eigenvalue: -0.450916
  constraint.phase_velocity: 11.5931
  constraint.torque_q31: -0.623736
  constraint.torque_q32: -0.819239
  constraint.torque_q41: 0.0106961
  constraint.torque_q42: -0.962264
  constraint.normal_force: -0.506517
  constraint.friction+: -0.3724
  constraint.friction-: -0.167549
  constraint.torso: 0.0312297
  constraint.reach: -0.4
  constraint.clearance: 3.99254e-05
  constraint.corner_current_back: -3.9684
  constraint.corner_target_near: -0.614236
  constraint.clearance_mid: -4.76185
  constraint.swing_descent: -12.5545
  constraint.impact_friction+: -0.516543
  constraint.impact_friction-: -0.483319
  constraint.liftoff: -0.0453848
  constraint.speed_min: 0.999993
