format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24669137977162464
  theta_minus: 0.55299292915071674
bezier:
  degree: 5
  coefficients:
    q31: [-0.13091993788273487, -0.65015671320229118, 0.43347426382628718, 0.37262925629692867, 0.24603301136039621, 0.15071668991311132]
    q32: [0.15071668991311132, -0.5913330613106198, -0.39571806759346662, -0.56671805760321126, -0.28020734889587129, -0.13091993788273487]
    q41: [0.094153538830832217, -0.1232693462564638, 0, 0.57148215769578448, 0.92230540459197641, 1.1302489010838226]
    q42: [1.1302489010838226, 1.3244917152261069, 1.4574556811014947, 0.89176766102352745, 0.51338261264765095, 0.094153538830832217]
properties:
  dtheta_plus: 0.44379508275298341
  step_length: 0.55000000000000004
  step_height: -0.20000000000000001
  step_duration: 1.5995215384828214
  speed: 0.34385282521527416
  max_abs_torque: 92.586204371743435
  min_normal_force_mg: 1.05109100168182
  max_friction_ratio: 0.38987296593405069
  swing_clearance_mid: 0.093242182081450686
  cost_of_transport: 0.47827739196592545
  torque_cost: 5206.5408867004326
  zero_dynamics_eigenvalue: 0.40060473557960635
  impact_friction_ratio: 0.19806008107579195
  liftoff_velocity: 0.33662797026078151
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5206.53
  max_constraint_violation: 6.66823e-06
  feasible: true
  evaluations: 2789
  seconds: 0.68132
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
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
  constraint.periodicity: -5.40986e-06
  constraint.eigenvalue: -0.499395
  constraint.phase_velocity: -0.000498984
  constraint.torque_q31: -0.827965
  constraint.torque_q32: -0.984774
  constraint.torque_q41: -0.62162
  constraint.torque_q42: -0.997224
  constraint.normal_force: -0.851091
  constraint.friction+: -0.115754
  constraint.friction-: -0.460664
  constraint.torso: -0.497356
  constraint.contact_pull: 6.66823e-06
  constraint.reach: -0.362874
  constraint.clearance: 9.97091e-12
  constraint.corner_previous_front: -2.5223e-10
  constraint.corner_current_front: -2.19117
  constraint.clearance_mid: -0.864844
  constraint.swing_descent: -6.50677
  constraint.touchdown_forward: 2.33057e-10
  constraint.impact_friction+: -0.684758
  constraint.impact_friction-: -0.296186
  constraint.liftoff: -0.189954
  constraint.speed_min: -0.146274
