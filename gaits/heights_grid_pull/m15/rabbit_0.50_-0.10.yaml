format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24744159357661799
  theta_minus: 0.42289388476690137
bezier:
  degree: 5
  coefficients:
    q31: [-0.16770743744828398, -0.099634749499643183, -0.16541116063280994, 0.33445823648210243, 0.051895785330554597, 0.12091305006968121]
    q32: [0.12091305006968121, 0.087625260726187357, -0.46971629330843678, -0.70283041707156613, -0.29618859374890943, -0.16770743744828398]
    q41: [0.010197895984241942, -0.039131929423198562, 4.6586812098986519e-21, 0.1633849312653459, 0.63253050104742503, 0.77362787763535024]
    q42: [0.77362787763535024, 0.86969887807908519, 1.1981347995734879, 1.189541277909099, 0, 0.010197895984241942]
properties:
  dtheta_plus: 0.80654733374786325
  step_length: 0.5
  step_height: -0.10000000000000001
  step_duration: 1.4029691424209192
  speed: 0.35638702583095722
  max_abs_torque: 63.239849967566663
  min_normal_force_mg: 1.0736307676994457
  max_friction_ratio: 0.50000513196933749
  swing_clearance_mid: 0.074943629029165182
  cost_of_transport: 0.25388791504240771
  torque_cost: 2134.9840820538066
  zero_dynamics_eigenvalue: 0.485885517509967
  impact_friction_ratio: 0.22122638565522112
  liftoff_velocity: 0.43096355323499747
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2134.98
  max_constraint_violation: 6.03694e-06
  feasible: true
  evaluations: 2550
  seconds: 0.624711
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: 2.59403e-07
  constraint.eigenvalue: -0.414114
  constraint.phase_velocity: -1.94819e-05
  constraint.torque_q31: -0.920392
  constraint.torque_q32: -0.984636
  constraint.torque_q41: -0.822296
  constraint.torque_q42: -0.988239
  constraint.normal_force: -0.874729
  constraint.friction+: 6.03694e-06
  constraint.friction-: -0.43847
  constraint.torso: -0.825837
  constraint.contact_pull: 3.28102e-07
  constraint.reach: -0.366159
  constraint.clearance: 1.45361e-06
  constraint.corner_previous_front: -1.05268e-07
  constraint.corner_current_front: -1.22248
  constraint.clearance_mid: -0.498873
  constraint.swing_descent: -5.3592
  constraint.touchdown_forward: -1.30583
  constraint.impact_friction+: -0.7042
  constraint.impact_friction-: -0.272192
  constraint.liftoff: -0.270476
  constraint.speed_min: -0.187954
