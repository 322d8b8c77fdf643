format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.079977742714066075
  theta_minus: 0.44754084312043796
bezier:
  degree: 5
  coefficients:
    q31: [-0.0018569249080945815, 0.17193354968092905, -0.03831441470692129, 0.32572814570561998, 0.075543460983369295, -0.015939982185650708]
    q32: [-0.015939982185650708, -0.21117305136877973, -0.82752204594607548, -0.26206788537571729, -0.22473955989857525, -0.0018569249080945815]
    q41: [0.11213038308065608, -0.18954700787175111, 0, 0.30948628908738857, 0.86310347143609856, 1.1953336693047765]
    q42: [1.1953336693047765, 1.614982783894481, 1.8, 1.8, 1.0382836770245043, 0.11213038308065608]
properties:
  dtheta_plus: 0.50412731879258033
  step_length: 0.34999999999999998
  step_height: -0.20000000000000001
  step_duration: 0.72534629564605102
  speed: 0.48252814152481771
  max_abs_torque: 27.34984787055884
  min_normal_force_mg: 0.19899207755170797
  max_friction_ratio: 0.24479324117003545
  swing_clearance_mid: 0.24557035155583856
  cost_of_transport: 0.42462279562216865
  torque_cost: 374.99199584156685
  zero_dynamics_eigenvalue: 0.20837398582968783
  impact_friction_ratio: 0.13257540767959758
  liftoff_velocity: 0.60411181492562915
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 374.992
  max_constraint_violation: 3.73516e-06
  feasible: true
  evaluations: 3635
  seconds: 0.602788
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -1.48559e-06
  constraint.eigenvalue: -0.691626
  constraint.phase_velocity: -2.84303
  constraint.torque_q31: -0.992414
  constraint.torque_q32: -0.989811
  constraint.torque_q41: -0.986913
  constraint.torque_q42: -0.966755
  constraint.normal_force: 3.73516e-06
  constraint.friction+: -0.109257
  constraint.friction-: -0.0510406
  constraint.torso: -0.743108
  constraint.reach: -0.4
  constraint.clearance: -5.52205e-07
  constraint.corner_previous_front: -0.180935
  constraint.corner_current_front: -3.31306
  constraint.clearance_mid: -3.91141
  constraint.swing_descent: -8.94699
  constraint.impact_friction+: -0.627088
  constraint.impact_friction-: -0.364238
  constraint.liftoff: -0.305852
  constraint.speed_min: -0.608429
