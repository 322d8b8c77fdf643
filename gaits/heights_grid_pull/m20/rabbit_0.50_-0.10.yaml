format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23902752605327002
  theta_minus: 0.42999621835963286
bezier:
  degree: 5
  coefficients:
    q31: [-0.13530422894598237, -0.037246249244837312, -0.2136097344989781, 0.40629480951999131, 0.083119602593959063, 0.16590839838975668]
    q32: [0.16590839838975668, 0.16093715693775004, -0.81339749024306496, -0.56200484732162348, -0.27855898416321678, -0.13530422894598237]
    q41: [0.0098235082754234912, -0.029876244598491593, 0, 0.082773428676403957, 0.60172158626880412, 0.74544574242975115]
    q42: [0.74544574242975115, 0.85336106971831249, 1.6552929463973554, 0.93907758107909434, 0, 0.0098235082754234912]
properties:
  dtheta_plus: 0.834140273540107
  step_length: 0.5
  step_height: -0.10000000000000001
  step_duration: 1.4096690353524621
  speed: 0.35469318503898617
  max_abs_torque: 65.10924640205441
  min_normal_force_mg: 1.1590569041803995
  max_friction_ratio: 0.50000519964003587
  swing_clearance_mid: 0.086277652325439491
  cost_of_transport: 0.26777887202299777
  torque_cost: 2212.3531557135934
  zero_dynamics_eigenvalue: 0.47479642113184978
  impact_friction_ratio: 0.21599659716776157
  liftoff_velocity: 0.45003408420195196
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2212.35
  max_constraint_violation: 6.4588e-06
  feasible: true
  evaluations: 2856
  seconds: 0.474385
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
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
  constraint.periodicity: 2.41814e-07
  constraint.eigenvalue: -0.425204
  constraint.phase_velocity: -1.73924e-05
  constraint.torque_q31: -0.914854
  constraint.torque_q32: -0.979831
  constraint.torque_q41: -0.81159
  constraint.torque_q42: -0.99073
  constraint.normal_force: -0.959208
  constraint.friction+: 6.4588e-06
  constraint.friction-: -0.481501
  constraint.torso: -0.803403
  constraint.contact_pull: 3.72541e-07
  constraint.reach: -0.362639
  constraint.clearance: 1.40976e-06
  constraint.corner_previous_front: -7.3816e-08
  constraint.corner_current_front: -1.56035
  constraint.clearance_mid: -0.725553
  constraint.swing_descent: -5.32898
  constraint.touchdown_forward: -1.27591
  constraint.impact_friction+: -0.699857
  constraint.impact_friction-: -0.277602
  constraint.liftoff: -0.276777
  constraint.speed_min: -0.182308
