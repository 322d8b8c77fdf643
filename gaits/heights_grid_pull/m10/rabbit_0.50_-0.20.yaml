format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22790876657677853
  theta_minus: 0.50528539909907655
bezier:
  degree: 5
  coefficients:
    q31: [-0.11285534792185903, -0.5514646271819843, 0.34247007155180115, 0.44727024070919774, 0.21497986257285645, 0.083498464391455862]
    q32: [0.083498464391455862, -0.60570891038677122, -0.29846638510244516, -0.70717780917349704, -0.28065051370513905, -0.11285534792185903]
    q41: [0.12631929327491936, -0.19290051592463481, 0.088951621236625589, 0.58595397672466421, 0.97587653881462955, 1.2]
    q42: [1.2, 1.3685435701555524, 1.3100013750950497, 1.7470964195630427, 0.63175989388447484, 0.12631929327491936]
properties:
  dtheta_plus: 0.41907248243391942
  step_length: 0.5
  step_height: -0.20000000000000001
  step_duration: 1.5432431514232325
  speed: 0.323993014023022
  max_abs_torque: 88.85010368591557
  min_normal_force_mg: 0.97355286883178815
  max_friction_ratio: 0.33084586437561214
  swing_clearance_mid: 0.14438710259604054
  cost_of_transport: 0.54056388190647309
  torque_cost: 5123.4154078705214
  zero_dynamics_eigenvalue: 0.41313807323641011
  impact_friction_ratio: 0.16510438551462761
  liftoff_velocity: 0.3210329451468143
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5123.4
  max_constraint_violation: 6.64569e-06
  feasible: true
  evaluations: 2874
  seconds: 0.676279
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -5.60819e-06
  constraint.eigenvalue: -0.486862
  constraint.phase_velocity: -0.000489291
  constraint.torque_q31: -0.838004
  constraint.torque_q32: -0.984699
  constraint.torque_q41: -0.651542
  constraint.torque_q42: -0.997983
  constraint.normal_force: -0.773553
  constraint.friction+: -0.164681
  constraint.friction-: -0.440039
  constraint.torso: -0.428417
  constraint.contact_pull: 6.64569e-06
  constraint.reach: -0.4
  constraint.clearance: 4.21774e-12
  constraint.corner_previous_front: -8.44065e-10
  constraint.corner_current_front: -2.93516
  constraint.clearance_mid: -1.88774
  constraint.swing_descent: -7.06252
  constraint.touchdown_forward: 2.42756e-10
  constraint.impact_friction+: -0.65622
  constraint.impact_friction-: -0.330422
  constraint.liftoff: -0.19795
  constraint.speed_min: -0.0800715
