format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2948266435762979
  theta_minus: 0.22536110898974498
bezier:
  degree: 5
  coefficients:
    q31: [-0.82297552957415188, -0.81516438028441707, -0.68694016820446391, 0.78645695834468166, -0.023088881333376533, -0.035885301756473836]
    q32: [-0.035885301756473836, -0.22287305901454513, -0.89098340701834811, -1.1261705592390441, -1.4179817903610052, -0.82297552957415188]
    q41: [0.61947486770942051, 0.44743036256396995, 5.2625788530686364e-20, 7.0453179338548626e-14, 2.3071465481221445e-14, 0.085669917206150206]
    q42: [0.085669917206150206, 0.24649399699212354, 1.7999999999999881, 1.8, 1.6371351553631837, 0.61947486770942051]
properties:
  dtheta_plus: 0.71080805550516635
  step_length: 0.40000000000000002
  step_height: 0.050000000000000003
  step_duration: 1.2014330118265129
  speed: 0.33293574927817954
  max_abs_torque: 37.845214176115718
  min_normal_force_mg: 0.55620172765566822
  max_friction_ratio: 0.47430263444987458
  swing_clearance_mid: 0.20405870679499305
  cost_of_transport: 0.3039266130508903
  torque_cost: 1207.9288383839039
  zero_dynamics_eigenvalue: 0.53401924810873513
  impact_friction_ratio: 0.019234596050926821
  liftoff_velocity: 0.40518696951077254
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1207.93
  max_constraint_violation: 2.76345e-06
  feasible: true
  evaluations: 1569
  seconds: 0.377505
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.44717e-06
  constraint.eigenvalue: -0.365981
  constraint.phase_velocity: -1.61478
  constraint.torque_q31: -0.941559
  constraint.torque_q32: -0.936344
  constraint.torque_q41: -0.969071
  constraint.torque_q42: -0.985103
  constraint.normal_force: -0.356201
  constraint.friction+: -0.0142922
  constraint.friction-: -0.280908
  constraint.torso: -0.466316
  constraint.contact_pull: 2.76345e-06
  constraint.reach: -0.263968
  constraint.clearance: 6.07076e-11
  constraint.corner_current_back: -3.01103
  constraint.corner_target_near: -3.09264
  constraint.clearance_mid: -3.08117
  constraint.swing_descent: -15.7437
  constraint.touchdown_forward: 5.38572e-10
  constraint.impact_friction+: -0.519139
  constraint.impact_friction-: -0.480676
  constraint.liftoff: -0.412501
  constraint.speed_min: -0.109817
