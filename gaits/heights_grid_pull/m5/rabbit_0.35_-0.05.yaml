format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20330310307351027
  theta_minus: 0.25304220552036805
bezier:
  degree: 5
  coefficients:
    q31: [-0.25201222370845655, -0.082844693152409415, -0.11346147058427077, 0.29306777074538287, -0.10064909165832557, -0.051453141929330787]
    q32: [-0.051453141929330787, -0.023919255316922596, -0.34231720136974408, -0.91219915042611366, -0.52982828173818564, -0.25201222370845655]
    q41: [0.16259825957096971, 0.026722236898493179, 0, 6.6772369561709025e-16, 0.52545373530337847, 0.67417071320047484]
    q42: [0.67417071320047484, 0.79267245971793332, 0.92106391511173791, 1.8, 0.48992497123791706, 0.16259825957096971]
properties:
  dtheta_plus: 0.76788706935988271
  step_length: 0.34999999999999987
  step_height: -0.050000000000000003
  step_duration: 1.1666665120219419
  speed: 0.30000003976579154
  max_abs_torque: 44.290024954917257
  min_normal_force_mg: 0.88828835778750148
  max_friction_ratio: 0.39350282046573687
  swing_clearance_mid: 0.11168352649720265
  cost_of_transport: 0.26208758636491947
  torque_cost: 1125.7322816570043
  zero_dynamics_eigenvalue: 0.57132897569550878
  impact_friction_ratio: 0.12517708550235798
  liftoff_velocity: 0.40985941108341767
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1125.73
  max_constraint_violation: 3.72812e-06
  feasible: true
  evaluations: 850
  seconds: 0.177699
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -2.22786e-06
  constraint.eigenvalue: -0.328671
  constraint.phase_velocity: -0.0432998
  constraint.torque_q31: -0.912817
  constraint.torque_q32: -0.985845
  constraint.torque_q41: -0.92955
  constraint.torque_q42: -0.988361
  constraint.normal_force: -0.688288
  constraint.friction+: -0.115632
  constraint.friction-: -0.35871
  constraint.torso: -0.893193
  constraint.contact_pull: 3.72812e-06
  constraint.reach: -0.4
  constraint.clearance: 7.75689e-10
  constraint.corner_previous_front: 1.41047e-08
  constraint.corner_current_front: -1.82799
  constraint.clearance_mid: -1.23367
  constraint.swing_descent: -5.56218
  constraint.touchdown_forward: -6.40186e-09
  constraint.impact_friction+: -0.620336
  constraint.impact_friction-: -0.37192
  constraint.liftoff: -0.345581
  constraint.speed_min: -1.69782e-05
