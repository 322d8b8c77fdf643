format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11435157687434531
  theta_minus: 0.35744283385099379
bezier:
  degree: 5
  coefficients:
    q31: [-0.085196221047700235, 0.10006612275094599, 0.047439745750217574, 0.24527539624494893, 0.11414405834862562, 0.059767079180607655]
    q32: [0.059767079180607655, -0.080006555244569691, -0.57853831588036608, -0.5982206885898288, -0.30945606604250181, -0.085196221047700235]
    q41: [0.12608073701544256, -0.068718662273746844, 0, 9.4231091893060828e-17, 0.46229228528244609, 0.77974295800950499]
    q42: [0.77974295800950499, 1.189876006266851, 1.8, 1.8, 0.83900431299349976, 0.12608073701544256]
properties:
  dtheta_plus: 0.75261424105637265
  step_length: 0.35000000000000003
  step_height: -0.10000000000000001
  step_duration: 0.60462767456338296
  speed: 0.57886864052781561
  max_abs_torque: 18.40969376535152
  min_normal_force_mg: 0.20000042375755867
  max_friction_ratio: 0.28989687020763844
  swing_clearance_mid: 0.21959902331983722
  cost_of_transport: 0.17810181883722112
  torque_cost: 94.196675990305621
  zero_dynamics_eigenvalue: 0.35001361091104283
  impact_friction_ratio: 0.19657379374360368
  liftoff_velocity: 0.72159431389889006
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 94.1957
  max_constraint_violation: 8.70011e-06
  feasible: true
  evaluations: 799
  seconds: 0.128666
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -8.70011e-06
  constraint.eigenvalue: -0.549986
  constraint.phase_velocity: -6.55211
  constraint.torque_q31: -0.999246
  constraint.torque_q32: -0.996346
  constraint.torque_q41: -0.984937
  constraint.torque_q42: -0.996034
  constraint.normal_force: 2.89895e-06
  constraint.friction+: -0.0592437
  constraint.friction-: -0.140753
  constraint.torso: -0.84634
  constraint.reach: -0.4
  constraint.clearance: -4.21377e-07
  constraint.corner_previous_front: -0.274705
  constraint.corner_current_front: -2.93911
  constraint.clearance_mid: -3.39198
  constraint.swing_descent: -6.89906
  constraint.impact_friction+: -0.683493
  constraint.impact_friction-: -0.297728
  constraint.liftoff: -0.440607
  constraint.speed_min: -0.929577
