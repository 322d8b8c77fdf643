format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.08438193842624328
  theta_minus: 0.44230466403030905
bezier:
  degree: 5
  coefficients:
    q31: [0.28298992071198797, 0.51252557716167035, 0.18246897197586442, 0.6383618247415912, 0.58852539667058479, 0.2423046640303092]
    q32: [0.2423046640303092, -0.053949896587173196, 1.5, 0.077673741860171494, 0.1961794792412854, 0.28298992071198797]
    q41: [0.065256281723537563, -0.69213765115699422, 0.13772534187511373, 0.4052226793198741, 0.79173237823740228, 1.2]
    q42: [1.2, 1.4549874964087135, 1.1650280065381042, 1.7999986443446316, 0.67333242332252474, 0.065256281723537563]
properties:
  dtheta_plus: 0.41424109266593134
  step_length: 0.34999999999999998
  step_height: -0.20000000000000001
  step_duration: 1.1213086258151663
  speed: 0.31213529615502406
  max_abs_torque: 149.84162493168185
  min_normal_force_mg: 1.228264873336262
  max_friction_ratio: 0.18902739422725676
  swing_clearance_mid: 0.3395127903790866
  cost_of_transport: 1.4837694703251976
  torque_cost: 19159.263845659967
  zero_dynamics_eigenvalue: 0.45194327353634128
  impact_friction_ratio: 0.055013131962245443
  liftoff_velocity: 0.36661182464689884
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 19159.3
  max_constraint_violation: 6.50572e-06
  feasible: true
  evaluations: 3024
  seconds: 0.50684
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 1.93047e-06
  constraint.eigenvalue: -0.448057
  constraint.phase_velocity: -0.805701
  constraint.torque_q31: -0.0109249
  constraint.torque_q32: -0.74242
  constraint.torque_q41: -0.0634587
  constraint.torque_q42: -0.96384
  constraint.normal_force: -1.02873
  constraint.friction+: -0.383934
  constraint.friction-: -0.393288
  constraint.torso: -0.119147
  constraint.contact_pull: 6.50572e-06
  constraint.reach: -0.4
  constraint.clearance: -1.55982e-07
  constraint.corner_previous_front: -2.5569
  constraint.corner_current_front: -0.440961
  constraint.clearance_mid: -5.79026
  constraint.swing_descent: -10.6813
  constraint.touchdown_forward: 6.42619e-07
  constraint.impact_friction+: -0.554175
  constraint.impact_friction-: -0.444315
  constraint.liftoff: -0.374755
  constraint.speed_min: -0.0404436
