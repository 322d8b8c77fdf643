format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31637712454980227
  theta_minus: 0.31967263198192636
bezier:
  degree: 5
  coefficients:
    q31: [-0.5311837753281472, -0.60962246576902113, -0.11853065899596453, 0.10813111601955483, -0.033347141318252192, 0.14106075228023285]
    q32: [0.14106075228023285, 0.11757621447552731, 0.026929973467885445, -0.93934961414006357, -0.73145777610622043, -0.5311837753281472]
    q41: [0.096116965677728511, 0.35859119932699779, 6.5645053412208276e-21, 0, 1.9481757786848908e-20, 0.023727423524425771]
    q42: [0.023727423524425771, 0.14526644378629902, 1.4303360532597329, 1.3163154821930225, 0.1237793667568118, 0.096116965677728511]
properties:
  dtheta_plus: 0.87876022863520709
  step_length: 0.5
  step_duration: 1.2410142954673058
  speed: 0.40289624529403528
  max_abs_torque: 44.047329372993936
  min_normal_force_mg: 0.98412075151108469
  max_friction_ratio: 0.49999857008197895
  swing_clearance_mid: 0.08770759003436629
  cost_of_transport: 0.13732882798275012
  torque_cost: 866.8075501495332
  zero_dynamics_eigenvalue: 0.63486071505629427
  impact_friction_ratio: 0.26481120026243038
  liftoff_velocity: 0.38310980865482352
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 866.803
  max_constraint_violation: 9.37471e-06
  feasible: true
  evaluations: 2788
  seconds: 0.791
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.62539e-06
  constraint.eigenvalue: -0.265139
  constraint.phase_velocity: -0.756917
  constraint.torque_q31: -0.91377
  constraint.torque_q32: -0.984381
  constraint.torque_q41: -0.978652
  constraint.torque_q42: -0.977019
  constraint.normal_force: -0.784119
  constraint.friction+: -1.35606e-07
  constraint.friction-: -0.402916
  constraint.torso: -0.697194
  constraint.contact_pull: 9.37471e-06
  constraint.reach: -0.4
  constraint.clearance: 6.28547e-07
  constraint.clearance_mid: -0.754152
  constraint.swing_descent: -4.05146
  constraint.touchdown_forward: -7.91019e-07
  constraint.impact_friction+: -0.739328
  constraint.impact_friction-: -0.227352
  constraint.liftoff: -0.269691
  constraint.speed_min: -0.343021
