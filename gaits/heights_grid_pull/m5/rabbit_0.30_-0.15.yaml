format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15623712557610572
  theta_minus: 0.27003196050543216
bezier:
  degree: 5
  coefficients:
    q31: [-0.081412584516636299, -0.053412077258238086, 0.095530840009948062, 0.40590170379775725, -0.040775556533973779, -0.15557646888445376]
    q32: [-0.15557646888445376, -0.35308228745360803, -0.46450049512247499, -0.63061217276589765, -0.33583515743482623, -0.081412584516636299]
    q41: [0.19913405910128906, -0.10934901177936074, 1.1124586622103159e-19, 0.45716278315603742, 0.96921764898560414, 1.2]
    q42: [1.2, 1.3302944801896615, 1.3194792453806878, 1.8, 0.76577307494994484, 0.19913405910128906]
properties:
  dtheta_plus: 0.40788574131318428
  step_length: 0.30000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.9999923270110932
  speed: 0.30000230191433463
  max_abs_torque: 74.865514138204759
  min_normal_force_mg: 0.91833703769171549
  max_friction_ratio: 0.25479798000692361
  swing_clearance_mid: 0.16305405075896678
  cost_of_transport: 0.73565767792834924
  torque_cost: 4758.2709196899832
  zero_dynamics_eigenvalue: 0.49773171079693246
  impact_friction_ratio: 0.066946458953410268
  liftoff_velocity: 0.31087091429091457
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4758.27
  max_constraint_violation: 3.26116e-06
  feasible: true
  evaluations: 2392
  seconds: 0.597001
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.15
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
  constraint.periodicity: 1.22252e-06
  constraint.eigenvalue: -0.402268
  constraint.phase_velocity: -1.39729
  constraint.torque_q31: -0.932726
  constraint.torque_q32: -0.990502
  constraint.torque_q41: -0.754112
  constraint.torque_q42: -0.998784
  constraint.normal_force: -0.718721
  constraint.friction+: -0.23215
  constraint.friction-: -0.467504
  constraint.torso: -0.503669
  constraint.contact_pull: 2.6059e-06
  constraint.reach: -0.4
  constraint.clearance: -2.33027e-07
  constraint.corner_previous_front: -6.36799e-07
  constraint.corner_current_front: -3.0097
  constraint.clearance_mid: -2.26108
  constraint.swing_descent: -10.0745
  constraint.touchdown_forward: 3.26116e-06
  constraint.impact_friction+: -0.56568
  constraint.impact_friction-: -0.432086
  constraint.liftoff: -0.309807
  constraint.speed_min: -2.71488e-06
