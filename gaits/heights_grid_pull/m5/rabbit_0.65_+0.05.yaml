format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.44038335220993269
  theta_minus: 0.42574516818978075
bezier:
  degree: 5
  coefficients:
    q31: [-1.1227899823944281, -1.9685962994748145, -0.42615658052467004, 0.78242037261431141, 0.21965620920922457, 0.075721379091235053]
    q32: [0.075721379091235053, -0.55691987980234359, -0.3452865578561593, -1.3802197884599545, -1.4968712697304092, -1.1227899823944281]
    q41: [0.71126441341157531, 1.2276390671603363, 2.8322664173815668e-21, 0, 0.050187714901304456, 0.0464987312396761]
    q42: [0.0464987312396761, 0.15307149142832516, 1.8, 0.94248353285297215, 1.5743416684256386, 0.71126441341157531]
properties:
  dtheta_plus: 0.69026688868910402
  step_length: 0.65000000000000002
  step_height: 0.050000000000000003
  step_duration: 1.3164554303924074
  speed: 0.49375009969479089
  max_abs_torque: 69.615016688134119
  min_normal_force_mg: 0.7189044008335993
  max_friction_ratio: 0.45386807425044012
  swing_clearance_mid: 0.14331340100795065
  cost_of_transport: 0.38213873448556757
  torque_cost: 2948.3479137058184
  zero_dynamics_eigenvalue: 0.38629466833757592
  impact_friction_ratio: 0.099043151845199198
  liftoff_velocity: 0.20391548293903045
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2948.34
  max_constraint_violation: 3.58478e-06
  feasible: true
  evaluations: 2975
  seconds: 0.731105
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -3.58478e-06
  constraint.eigenvalue: -0.513705
  constraint.phase_velocity: -3.64433
  constraint.torque_q31: -0.78494
  constraint.torque_q32: -0.990635
  constraint.torque_q41: -0.94684
  constraint.torque_q42: -0.988213
  constraint.normal_force: -0.518904
  constraint.friction+: -0.0331642
  constraint.friction-: -0.287868
  constraint.torso: 5.39902e-10
  constraint.contact_pull: 2.05284e-06
  constraint.reach: -1.31957e-10
  constraint.clearance: -1.13411e-10
  constraint.corner_current_back: -1.60687
  constraint.corner_target_near: -4.10955
  constraint.clearance_mid: -1.86627
  constraint.swing_descent: -13.4052
  constraint.touchdown_forward: 8.98098e-10
  constraint.impact_friction+: -0.596126
  constraint.impact_friction-: -0.399005
  constraint.liftoff: -0.163861
  constraint.speed_min: -0.645898
