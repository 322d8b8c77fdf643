format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23995184146940796
  theta_minus: 0.15052005709389288
bezier:
  degree: 5
  coefficients:
    q31: [-0.75992971059193604, -0.68912309279612405, -0.40540350244415946, 0.265021106052925, -0.098886450137216808, -0.13943254332102917]
    q32: [-0.13943254332102917, -0.34627124889922523, -0.75002286910248117, -1.5, -1.4403285114475299, -0.75992971059193604]
    q41: [0.63857253486962873, 0.39560625173844621, 0, 0, 0, 0.17852199745441663]
    q42: [0.17852199745441663, 0.44322007898500249, 1.8000018, 1.6445293969725132, 1.8, 0.63857253486962873]
properties:
  dtheta_plus: 0.54221375138649841
  step_length: 0.29999999999999999
  step_height: 0.050000000000000003
  step_duration: 0.99997333324143345
  speed: 0.30000800024091046
  max_abs_torque: 38.468845577722604
  min_normal_force_mg: 0.69162729400067369
  max_friction_ratio: 0.22660190743258826
  swing_clearance_mid: 0.2096832078591403
  cost_of_transport: 0.48234986621122894
  torque_cost: 1739.7829827331529
  zero_dynamics_eigenvalue: 0.58111341909311387
  impact_friction_ratio: 0.031745754168907785
  liftoff_velocity: 0.41343412927326217
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1739.75
  max_constraint_violation: 5.89925e-06
  feasible: true
  evaluations: 1054
  seconds: 0.231292
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 5.87854e-06
  constraint.eigenvalue: -0.318887
  constraint.phase_velocity: -1.59108
  constraint.torque_q31: -0.934389
  constraint.torque_q32: -0.93968
  constraint.torque_q41: -0.962507
  constraint.torque_q42: -0.969065
  constraint.normal_force: -0.49163
  constraint.friction+: -0.189091
  constraint.friction-: -0.411156
  constraint.torso: -0.572287
  constraint.contact_pull: 5.89925e-06
  constraint.reach: 4.59778e-07
  constraint.clearance: 3.21412e-07
  constraint.corner_current_back: -2.90452
  constraint.corner_target_near: -3.66541
  constraint.clearance_mid: -3.19366
  constraint.swing_descent: -22.1218
  constraint.touchdown_forward: -3.82629e-06
  constraint.impact_friction+: -0.468018
  constraint.impact_friction-: -0.531478
  constraint.liftoff: -0.531262
  constraint.speed_min: 5.67794e-06
