format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46147158256781806
  theta_minus: 0.070666561986819643
bezier:
  degree: 5
  coefficients:
    q31: [-1.2243671995966805, -1.8023303587994146, -0.020066546648282887, -0.073468833771421924, 0.31668171735018952, -0.2228716240354835]
    q32: [-0.2228716240354835, -0.86448558547144971, 1.4999999999995115, -0.54010298513677035, -1.5, -1.2243671995966805]
    q41: [1.2000012, 1.3686959273249995, 0, 0, 0, 0.26128633798688139]
    q42: [0.26128633798688139, 0.54486249755653149, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999987
  step_height: 0.20000000000000001
  step_duration: 532138.14455463947
  speed: 6.5772394552343947e-07
  max_abs_torque: 76.284331006780548
  min_normal_force_mg: 0.43521801262593451
  max_friction_ratio: 0.38567942699237578
  swing_clearance_mid: 0.31522322932085711
  cost_of_transport: 1.1621737028468921
  torque_cost: 3739708255.9090014
  zero_dynamics_eigenvalue: 0.51720389346399498
  impact_friction_ratio: 0.23747392067199755
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.76885e+09
  max_constraint_violation: 68.0503
  feasible: false
  evaluations: 385
  seconds: 0.0922942
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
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
  constraint.periodicity: -1.70505
  constraint.eigenvalue: -0.382796
  constraint.phase_velocity: 68.0503
  constraint.torque_q31: -0.871764
  constraint.torque_q32: -0.920441
  constraint.torque_q41: -0.430888
  constraint.torque_q42: -0.988935
  constraint.normal_force: -0.250329
  constraint.friction+: -0.212793
  constraint.friction-: -0.0919622
  constraint.torso: -0.438636
  constraint.reach: -0.14607
  constraint.clearance: 0.273652
  constraint.corner_current_back: -4.75912
  constraint.corner_target_near: -1.24334
  constraint.clearance_mid: -5.30446
  constraint.swing_descent: -25.7998
  constraint.impact_friction+: -0.255423
  constraint.impact_friction-: -0.71752
  constraint.liftoff: -0.149615
  constraint.speed_min: 0.999998
