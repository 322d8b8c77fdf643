format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14163676751396914
  theta_minus: 0.31029561384666354
bezier:
  degree: 5
  coefficients:
    q31: [-0.16386642002262072, 0.051032109201557319, 0.075347055252970585, 0.035355954583080079, 0.13556097097137818, 0.11728831394162051]
    q32: [0.11728831394162051, -0.0082047890146710323, -0.41700332380051242, -0.89146876198034897, -0.46685568588174042, -0.16386642002262072]
    q41: [0.13635216062025715, -0.074683011666928395, 8.9639511574452478e-18, 2.6684846560960673e-18, 0.17314414762275457, 0.47790745541303997]
    q42: [0.47790745541303997, 0.91298285779398314, 1.8, 1.8, 0.9216550008410882, 0.13635216062025715]
properties:
  dtheta_plus: 0.87270289108648713
  step_length: 0.34999999999999987
  step_height: -0.050000000000000003
  step_duration: 0.59112638994061151
  speed: 0.59208995902748174
  max_abs_torque: 15.307425309468188
  min_normal_force_mg: 0.19999827294990744
  max_friction_ratio: 0.38111945993185636
  swing_clearance_mid: 0.20986900003360459
  cost_of_transport: 0.1517148709560677
  torque_cost: 69.872720173599788
  zero_dynamics_eigenvalue: 0.47739089261325196
  impact_friction_ratio: 0.22391381688520146
  liftoff_velocity: 0.69939840164408096
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69.8724
  max_constraint_violation: 6.29649e-06
  feasible: true
  evaluations: 884
  seconds: 0.137829
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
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
  constraint.periodicity: -5.42883e-06
  constraint.eigenvalue: -0.422609
  constraint.phase_velocity: -6.81691
  constraint.torque_q31: -0.999289
  constraint.torque_q32: -0.989586
  constraint.torque_q41: -0.998796
  constraint.torque_q42: -0.996013
  constraint.normal_force: 6.29649e-06
  constraint.friction+: -0.023775
  constraint.friction-: -0.176219
  constraint.torso: -0.916185
  constraint.reach: -0.4
  constraint.clearance: -1.52534e-08
  constraint.corner_previous_front: -0.513863
  constraint.corner_current_front: -2.93241
  constraint.clearance_mid: -3.19738
  constraint.swing_descent: -5.0942
  constraint.impact_friction+: -0.706421
  constraint.impact_friction-: -0.269415
  constraint.liftoff: -0.463379
  constraint.speed_min: -0.973646
