format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41999975846792115
  theta_minus: 0.29212854361035878
bezier:
  degree: 5
  coefficients:
    q31: [-1.1091325807959533, -1.3214266678003712, -0.58926238917059315, 0.41034984311995354, -0.397529925611457, -0.22214657856554915]
    q32: [-0.22214657856554915, -0.28433279154254376, -0.10792907122163813, -0.57243853795614452, -1.5, -1.1091325807959533]
    q41: [0.40073313145074341, 0.81573151153072332, 0, 3.8963515573697816e-20, 0.034940533466878469, 0.051017731146494834]
    q42: [0.051017731146494834, 0.15717103549739378, 1.8, 1.2168585458510406, 0.76300404122708931, 0.40073313145074341]
properties:
  dtheta_plus: 0.91612463017608747
  step_length: 0.55000000000000016
  step_height: 0.050000000000000003
  step_duration: 1.3153474686318918
  speed: 0.4181404633500086
  max_abs_torque: 108.12361307965631
  min_normal_force_mg: 1.1047266135492848
  max_friction_ratio: 0.50000010141028406
  swing_clearance_mid: 0.1348495909886186
  cost_of_transport: 0.36184619937509843
  torque_cost: 3399.3483218164897
  zero_dynamics_eigenvalue: 0.54551821547102608
  impact_friction_ratio: 0.22135272965637609
  liftoff_velocity: 0.3101031935825912
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3399.34
  max_constraint_violation: 3.99125e-06
  feasible: true
  evaluations: 3893
  seconds: 0.758073
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -1.57954e-06
  constraint.eigenvalue: -0.354482
  constraint.phase_velocity: -0.908331
  constraint.torque_q31: -0.69309
  constraint.torque_q32: -0.480411
  constraint.torque_q41: -0.958296
  constraint.torque_q42: -0.965494
  constraint.normal_force: -0.904726
  constraint.friction+: 5.74814e-07
  constraint.friction-: -0.292836
  constraint.torso: -0.122598
  constraint.contact_pull: 3.99125e-06
  constraint.reach: -0.4
  constraint.clearance: 1.37129e-08
  constraint.corner_current_back: -1.89288
  constraint.corner_target_near: -0.363299
  constraint.clearance_mid: -1.69699
  constraint.swing_descent: -6.95056
  constraint.touchdown_forward: 2.15852e-07
  constraint.impact_friction+: -0.704305
  constraint.impact_friction-: -0.272062
  constraint.liftoff: -0.206329
  constraint.speed_min: -0.393822
