format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24430272376299003
  theta_minus: 0.39935196036084641
bezier:
  degree: 5
  coefficients:
    q31: [-0.14615267653751662, 0.04928404651830573, -0.056458090829025032, 0.072326416268902197, 0.14630662895086505, 0.32767538890477671]
    q32: [0.32767538890477671, 0.44706857270911338, -0.55817170468031796, -0.96982752439501296, -0.34878177377950986, -0.14615267653751662]
    q41: [0.0032507464200296913, -0.012083887337748553, 0, 2.4762308087309006e-16, 0.27597135247697535, 0.34290398378311593]
    q42: [0.34290398378311593, 0.42738355081418378, 1.5774158516850001, 0.94154021017639111, 0, 0.0032507464200296913]
properties:
  dtheta_plus: 1.0757167329130051
  step_length: 0.50000000000000011
  step_height: -0.050000000000000003
  step_duration: 1.3133875176081129
  speed: 0.38069495354317018
  max_abs_torque: 43.610903695795535
  min_normal_force_mg: 1.1251121385850078
  max_friction_ratio: 0.40707152733856128
  swing_clearance_mid: 0.071020850597910745
  cost_of_transport: 0.18760883864583289
  torque_cost: 801.90595557751476
  zero_dynamics_eigenvalue: 0.53342577385910805
  impact_friction_ratio: 0.23494894583069337
  liftoff_velocity: 0.51538510130277659
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 801.904
  max_constraint_violation: 3.20928e-06
  feasible: true
  evaluations: 614
  seconds: 0.0982443
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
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
  constraint.periodicity: -1.85323e-06
  constraint.eigenvalue: -0.366574
  constraint.phase_velocity: -0.0540466
  constraint.torque_q31: -0.959625
  constraint.torque_q32: -0.91547
  constraint.torque_q41: -0.944716
  constraint.torque_q42: -0.991491
  constraint.normal_force: -0.925732
  constraint.friction+: -0.122499
  constraint.friction-: -0.424661
  constraint.torso: -0.820831
  constraint.contact_pull: 3.20928e-06
  constraint.reach: -0.4
  constraint.clearance: 1.2794e-10
  constraint.corner_previous_front: 1.03837e-09
  constraint.corner_current_front: -1.12101
  constraint.clearance_mid: -0.420417
  constraint.swing_descent: -4.16771
  constraint.touchdown_forward: 7.45326e-10
  constraint.impact_friction+: -0.715467
  constraint.impact_friction-: -0.258025
  constraint.liftoff: -0.317272
  constraint.speed_min: -0.269002
