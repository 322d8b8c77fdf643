format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1488973658611103
  theta_minus: 0.44823477491769886
bezier:
  degree: 5
  coefficients:
    q31: [-0.1513255556814859, 0.066573060289336683, 0.07895749997303135, 0.16584691980045602, 0.195450978807899, 0.21375741458244915]
    q32: [0.21375741458244915, 0.098069785786789904, -0.39192664036685576, -0.77292082392255212, -0.4542631120186591, -0.1513255556814859]
    q41: [0.12897210019513902, -0.059524987006569607, 8.5552758778633828e-18, 3.1671310108931075e-17, 0.31400158069908052, 0.59307044122488728]
    q42: [0.59307044122488728, 1.0113000899876952, 1.8, 1.8, 0.99514396898307733, 0.12897210019513902]
properties:
  dtheta_plus: 0.99048167190028469
  step_length: 0.45000000000000007
  step_height: -0.10000000000000001
  step_duration: 0.60788549952570314
  speed: 0.74027098911079192
  max_abs_torque: 16.018405378546426
  min_normal_force_mg: 0.1904990024026231
  max_friction_ratio: 0.35443783749030611
  swing_clearance_mid: 0.22357234408512641
  cost_of_transport: 0.16069781069777925
  torque_cost: 83.853325544078757
  zero_dynamics_eigenvalue: 0.36249288430156729
  impact_friction_ratio: 0.23827482209119316
  liftoff_velocity: 0.7678347993568323
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 83.8528
  max_constraint_violation: 9.76636e-06
  feasible: true
  evaluations: 561
  seconds: 0.0912967
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.1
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
  constraint.periodicity: -9.76636e-06
  constraint.eigenvalue: -0.537507
  constraint.phase_velocity: -11.4524
  constraint.torque_q31: -0.998255
  constraint.torque_q32: -0.992036
  constraint.torque_q41: -0.996405
  constraint.torque_q42: -0.988596
  constraint.normal_force: 8.22028e-06
  constraint.friction+: -0.0430216
  constraint.friction-: -0.153775
  constraint.torso: -0.89657
  constraint.reach: -0.4
  constraint.clearance: -5.40322e-07
  constraint.corner_previous_front: -0.240396
  constraint.corner_current_front: -3.29993
  constraint.clearance_mid: -3.47145
  constraint.swing_descent: -4.95438
  constraint.impact_friction+: -0.718169
  constraint.impact_friction-: -0.254598
  constraint.liftoff: -0.376381
  constraint.speed_min: -1.46759
