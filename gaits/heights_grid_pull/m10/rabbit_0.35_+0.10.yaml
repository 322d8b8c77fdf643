format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29032207418055234
  theta_minus: 0.19289861930188723
bezier:
  degree: 5
  coefficients:
    q31: [-1.156648376989291, -1.7165325172191941, -0.70631924683728753, -0.010316387117149484, 0.036460032116413597, -0.367322593678303]
    q32: [-0.367322593678303, -1.0755726722365255, 1.0920378759218077, -1.0174634946083618, -1.4999970000014999, -1.156648376989291]
    q41: [1.0207392673095768, 1.2997440515575502, 0, 0, 1.6499143021329703e-18, 0.40852908765247986]
    q42: [0.40852908765247986, 1.0045565784950046, 1.8, 0.15409385659211228, 1.8, 1.0207392673095768]
properties:
  dtheta_plus: 0.36144521651382844
  step_length: 0.34999999999999992
  step_height: 0.10000000000000001
  step_duration: 1.1666683732212875
  speed: 0.29999956117231075
  max_abs_torque: 105.28419473336832
  min_normal_force_mg: 0.77324067601504709
  max_friction_ratio: 0.29235784380455165
  swing_clearance_mid: 0.18726112067536443
  cost_of_transport: 0.90106532179682486
  torque_cost: 9681.0379233963886
  zero_dynamics_eigenvalue: 0.47013180201923532
  impact_friction_ratio: 0.19547219431403207
  liftoff_velocity: 0.11435672018766074
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9681.03
  max_constraint_violation: 2.87845e-06
  feasible: true
  evaluations: 4063
  seconds: 1.00333
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: 1.85613e-07
  constraint.eigenvalue: -0.429868
  constraint.phase_velocity: -1.55294
  constraint.torque_q31: -0.855387
  constraint.torque_q32: -0.868299
  constraint.torque_q41: -0.507344
  constraint.torque_q42: -0.980119
  constraint.normal_force: -0.573241
  constraint.friction+: -0.342783
  constraint.friction-: -0.348994
  constraint.torso: 5.92814e-08
  constraint.contact_pull: -9.09929e-07
  constraint.reach: -1.08538e-05
  constraint.clearance: 2.8889e-07
  constraint.corner_current_back: -1.98093
  constraint.corner_target_near: -1.23983
  constraint.clearance_mid: -2.74522
  constraint.swing_descent: -24.1308
  constraint.touchdown_forward: -5.75227
  constraint.impact_friction+: -0.298871
  constraint.impact_friction-: -0.682554
  constraint.liftoff: -0.209463
  constraint.speed_min: 2.87845e-06
