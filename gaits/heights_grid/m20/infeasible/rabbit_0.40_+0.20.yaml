format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.57355419181910816
  theta_minus: 0.019507910026748773
bezier:
  degree: 5
  coefficients:
    q31: [-1.3643999620549363, -2.2574130311235852, -0.63110440449929917, 0.081305212444700889, 0.19722558719752234, -0.39661165686652455]
    q32: [-0.39661165686652455, -1.3452604278476588, 1.5, -1.4510864268919399, -1.5, -1.3643999620549363]
    q41: [0.96553208252433209, 1.1659752775654357, 0, 0, 0, 0.21607967583922225]
    q42: [0.21607967583922225, 0.51958027264479512, 1.8, 1.8, 1.8, 0.96553208252433209]
properties:
  dtheta_plus: 0
  step_length: 0.39999999999999997
  step_height: 0.20000000000000001
  step_duration: 593062.10184585978
  speed: 6.7446562300142088e-07
  max_abs_torque: 191.73933766579182
  min_normal_force_mg: 0.17342223813623442
  max_friction_ratio: 3.5977169092206345
  swing_clearance_mid: 0.24134479385042232
  cost_of_transport: 2.1616080434772993
  torque_cost: 16457738180.820524
  zero_dynamics_eigenvalue: 0.49172553558651544
  impact_friction_ratio: 0.080657829829126573
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.4758e+10
  max_constraint_violation: 350.358
  feasible: false
  evaluations: 1244
  seconds: 0.23444
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.2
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
  constraint.periodicity: -1.47356
  constraint.eigenvalue: -0.408274
  constraint.phase_velocity: 350.358
  constraint.torque_q31: 0.592902
  constraint.torque_q32: -0.296342
  constraint.torque_q41: -0.556823
  constraint.torque_q42: -0.973616
  constraint.normal_force: 0.0146276
  constraint.friction+: -0.45054
  constraint.friction-: 0.631271
  constraint.torso: 0.0831013
  constraint.reach: -0.4
  constraint.clearance: 0.26973
  constraint.corner_current_back: -4.62656
  constraint.corner_target_near: -1.39499
  constraint.clearance_mid: -3.8269
  constraint.swing_descent: -21.377
  constraint.impact_friction+: -0.578778
  constraint.impact_friction-: -0.417985
  constraint.liftoff: -0.184
  constraint.speed_min: 0.999997
