format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59665161168346637
  theta_minus: 0.12138936199355857
bezier:
  degree: 5
  coefficients:
    q31: [-1.3979193231190274, -2.3081855599094565, -0.64598399310457422, 0.32628617566413137, 0.19280338194270163, -0.25803444986106561]
    q32: [-0.25803444986106561, -1.0781261304633289, 1.4237886766895629, -1.3691374686831201, -1.4999999999179221, -1.3979193231190274]
    q41: [0.91584483203585398, 1.2332933050721917, 0, 0, 0, 0.072157032873979857]
    q42: [0.072157032873979857, 0.21420148912997033, 1.8, 1.8, 1.7999999999996512, 0.91584483203585398]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999994
  step_height: 0.20000000000000001
  step_duration: 718040.9736770225
  speed: 6.9633909251660872e-07
  max_abs_torque: 110.37640381411353
  min_normal_force_mg: 0.61772568693493513
  max_friction_ratio: 0.85223222104769369
  swing_clearance_mid: 0.23350939673039361
  cost_of_transport: 1.286130950549301
  torque_cost: 7767931272.9095421
  zero_dynamics_eigenvalue: 0.45343088403325349
  impact_friction_ratio: 0.21651325415273101
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.87362e+09
  max_constraint_violation: 175.709
  feasible: false
  evaluations: 864
  seconds: 0.16975
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -1.07065
  constraint.eigenvalue: -0.446569
  constraint.phase_velocity: 175.709
  constraint.torque_q31: -0.475567
  constraint.torque_q32: -0.702126
  constraint.torque_q41: -0.65583
  constraint.torque_q42: -0.979415
  constraint.normal_force: -0.431516
  constraint.friction+: -0.522166
  constraint.friction-: 0.24954
  constraint.torso: 0.121945
  constraint.contact_pull: -0.631516
  constraint.reach: -0.4
  constraint.clearance: 0.236689
  constraint.corner_current_back: -4.49161
  constraint.corner_target_near: -0.683433
  constraint.clearance_mid: -3.67019
  constraint.swing_descent: -15.1771
  constraint.touchdown_forward: 5.0182
  constraint.impact_friction+: -0.700287
  constraint.impact_friction-: -0.277067
  constraint.liftoff: -0.138677
  constraint.speed_min: 0.999997
