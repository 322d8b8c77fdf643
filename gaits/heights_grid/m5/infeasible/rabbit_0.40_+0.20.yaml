format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.57999279654911085
  theta_minus: 0.014519275737804205
bezier:
  degree: 5
  coefficients:
    q31: [-1.3070958826113019, -2.3301041275091929, -0.86073956905144855, 0.57557992049214513, 0.3582099799900223, -0.36260618556679125]
    q32: [-0.36260618556679125, -1.5108140812990674, 0.50274641688298471, -1.4990094493432427, -1.4999999999186582, -1.3070958826113019]
    q41: [0.9638001378899318, 1.1049717683583058, 6.0008250309151106e-10, 0.0095039563859286892, 1.9874674659931683e-23, 0.26384488837474041]
    q42: [0.26384488837474041, 0.63005260662902907, 1.7999999999994245, 0.50886423689768401, 1.7999999999767644, 0.9638001378899318]
properties:
  dtheta_plus: 0.51210198018945352
  step_length: 0.40000000000000002
  step_height: 0.20000000000000001
  step_duration: 35671.259236481521
  speed: 1.1213509378746971e-05
  max_abs_torque: 17025141373.357042
  min_normal_force_mg: -52829264.220667832
  max_friction_ratio: 32.907656271920686
  swing_clearance_mid: 0.10426696483650372
  cost_of_transport: 2714805.8273385232
  torque_cost: 3687910832611112.5
  zero_dynamics_eigenvalue: 916887.21048168733
  impact_friction_ratio: 0.003535501873466765
  liftoff_velocity: 0.19290654241907002
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.61485e+19
  max_constraint_violation: 2.86168e+14
  feasible: false
  evaluations: 931
  seconds: 0.33016
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.speed_min: 0.3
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
  constraint.periodicity: -543428
  constraint.eigenvalue: 916886
  constraint.phase_velocity: 1.72445e+12
  constraint.torque_q31: 2.86168e+14
  constraint.torque_q32: 6.59307e+13
  constraint.torque_q41: 4.19715e+13
  constraint.torque_q42: 5.57626e+12
  constraint.normal_force: 1.31307e+07
  constraint.friction+: 862266
  constraint.friction-: 1.22684e+07
  constraint.torso: 0.136283
  constraint.clearance: 0.226165
  constraint.corner_current_back: -2.05952
  constraint.corner_target_near: -2.98045
  constraint.clearance_mid: -1.08534
  constraint.swing_descent: -26.9559
  constraint.impact_friction+: -0.503532
  constraint.impact_friction-: -0.496461
  constraint.liftoff: -0.273419
  constraint.speed_min: 0.999997
