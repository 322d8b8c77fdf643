format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.6408834373532456
  theta_minus: 0.15329711119757561
bezier:
  degree: 5
  coefficients:
    q31: [-0.33000984206617445, -0.54940259455227913, 0.12144497376535697, -0.41637260520758684, 0.51415224727969344, 0.50464596757607127]
    q32: [0.50464596757607127, 0.08272969971072669, 0.45525418238995818, -1.177658110671018, -0.48672209254598153, -0.33000984206617445]
    q41: [0.089590961714297326, -0.066601051326272462, 6.6304817539220018e-14, 0, 0, 0.0086404395314483295]
    q42: [0.0086404395314483295, 0.17875631813359816, 1.7999999999999603, 1.8, 0.30051429598774676, 0.089590961714297326]
properties:
  dtheta_plus: 0
  step_length: 0.59999999999999998
  step_height: 0.14999999999999999
  step_duration: 794180.54855081881
  speed: 7.5549571327936716e-07
  max_abs_torque: 26.546014839796726
  min_normal_force_mg: 0.97767258822530001
  max_friction_ratio: 0.52172028227122791
  swing_clearance_mid: 0.12626318407857784
  cost_of_transport: 0.17162351144290605
  torque_cost: 488237163.14143986
  zero_dynamics_eigenvalue: 0.57336397720353971
  impact_friction_ratio: 0.61303091576654645
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.01894e+08
  max_constraint_violation: 6.99285
  feasible: false
  evaluations: 6383
  seconds: 1.67175
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.15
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
  constraint.periodicity: -0.987131
  constraint.eigenvalue: -0.326636
  constraint.phase_velocity: 6.99285
  constraint.torque_q31: -0.687265
  constraint.torque_q32: -0.935171
  constraint.torque_q41: -0.906545
  constraint.torque_q42: -0.972552
  constraint.normal_force: -0.681548
  constraint.friction+: -0.531425
  constraint.friction-: -0.148084
  constraint.torso: -0.37504
  constraint.contact_pull: 0.029657
  constraint.reach: -0.4
  constraint.clearance: 0.029416
  constraint.corner_current_back: -1.84285
  constraint.corner_target_near: -8.37686e-06
  constraint.clearance_mid: -1.52526
  constraint.swing_descent: -6.88943
  constraint.touchdown_forward: -0.634104
  constraint.impact_friction+: -0.948918
  constraint.impact_friction-: 0.0963648
  constraint.liftoff: -0.324859
  constraint.speed_min: 0.999992
