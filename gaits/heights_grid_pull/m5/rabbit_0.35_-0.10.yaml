format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20956405793784327
  theta_minus: 0.26300815878622602
bezier:
  degree: 5
  coefficients:
    q31: [-0.23034099950118364, -0.35746567950599517, -0.19881025716400702, 0.52962634886852189, -0.14523424906018784, -0.21493781617209065]
    q32: [-0.21493781617209065, -0.40426544232193451, -0.50167460129301067, -0.52493110565582457, -0.29258077402060634, -0.23034099950118364]
    q41: [0.062806191950713006, 0.1355361253950246, 4.9763185651190145e-21, 0.095313411959978611, 0.76105249946859954, 0.97714425874066568]
    q42: [0.97714425874066568, 1.1565266292629408, 1.0128208116709598, 1.2760534067475859, 1.2533440641403475e-20, 0.062806191950713006]
properties:
  dtheta_plus: 0.496495513822024
  step_length: 0.34999999999999998
  step_height: -0.10000000000000001
  step_duration: 1.1666590996626549
  speed: 0.30000194581365214
  max_abs_torque: 53.539591721883895
  min_normal_force_mg: 0.89491772606862774
  max_friction_ratio: 0.43444708445476321
  swing_clearance_mid: 0.081793157001100902
  cost_of_transport: 0.41181639105323781
  torque_cost: 2628.6825477181142
  zero_dynamics_eigenvalue: 0.54193949005096909
  impact_friction_ratio: 0.10634532807525229
  liftoff_velocity: 0.33134878268398327
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2628.68
  max_constraint_violation: 1.28041e-06
  feasible: true
  evaluations: 4166
  seconds: 1.01334
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 3.75264e-07
  constraint.eigenvalue: -0.358061
  constraint.phase_velocity: -0.863204
  constraint.torque_q31: -0.919142
  constraint.torque_q32: -0.995432
  constraint.torque_q41: -0.872601
  constraint.torque_q42: -0.981488
  constraint.normal_force: -0.696345
  constraint.friction+: -0.0667002
  constraint.friction-: -0.420588
  constraint.torso: -0.744589
  constraint.contact_pull: 3.36745e-07
  constraint.reach: -0.0115701
  constraint.clearance: 1.28041e-06
  constraint.corner_previous_front: 2.03576e-07
  constraint.corner_current_front: -1.37547
  constraint.clearance_mid: -0.635863
  constraint.swing_descent: -7.53655
  constraint.touchdown_forward: -6.7095
  constraint.impact_friction+: -0.602945
  constraint.impact_friction-: -0.391447
  constraint.liftoff: -0.317098
  constraint.speed_min: -3.53333e-06
