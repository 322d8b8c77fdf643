format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3428377401047687
  theta_minus: 0.49653542986349186
bezier:
  degree: 5
  coefficients:
    q31: [-0.38021572955586552, -0.6772252009921027, 0.25141181217975506, 0.025025937112223208, 0.32559379288750329, 0.46578522906838826]
    q32: [0.46578522906838826, 0.10359148657102313, 0.22602712501524602, -1.5, -0.50254597189106276, -0.38021572955586552]
    q41: [0.027349687094148249, 0.22359874737606547, 0, 2.0843850293504867e-16, 1.3370050848241812e-15, 0.014094109782161739]
    q42: [0.014094109782161739, 0.26131093520008147, 0.89449994209200689, 1.6384510134795058, 0, 0.027349687094148249]
properties:
  dtheta_plus: 0.76941947503661157
  step_length: 0.6499999999999998
  step_height: -0.050000000000000003
  step_duration: 1.5597322085698253
  speed: 0.4167382044357526
  max_abs_torque: 51.665897215792107
  min_normal_force_mg: 1.1425131004687776
  max_friction_ratio: 0.44985283515512886
  swing_clearance_mid: 0.066105897754272502
  cost_of_transport: 0.17195655705848392
  torque_cost: 1243.8077766280035
  zero_dynamics_eigenvalue: 0.48862338811889711
  impact_friction_ratio: 0.32308234333530561
  liftoff_velocity: 0.42895349125029247
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1243.8
  max_constraint_violation: 3.75918e-06
  feasible: true
  evaluations: 919
  seconds: 0.144648
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -2.698e-06
  constraint.eigenvalue: -0.411377
  constraint.phase_velocity: -0.000221233
  constraint.torque_q31: -0.882406
  constraint.torque_q32: -0.959159
  constraint.torque_q41: -0.974101
  constraint.torque_q42: -0.992855
  constraint.normal_force: -0.943215
  constraint.friction+: -0.0624544
  constraint.friction-: -0.457019
  constraint.torso: -0.783092
  constraint.contact_pull: 3.75918e-06
  constraint.reach: -0.4
  constraint.clearance: 1.2009e-08
  constraint.corner_previous_front: -0.0785517
  constraint.corner_current_front: -0.919823
  constraint.clearance_mid: -0.322118
  constraint.swing_descent: -5.31375
  constraint.touchdown_forward: -1.91719e-09
  constraint.impact_friction+: -0.78322
  constraint.impact_friction-: -0.168349
  constraint.liftoff: -0.257491
  constraint.speed_min: -0.389184
