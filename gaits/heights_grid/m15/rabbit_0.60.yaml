format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37215107333662856
  theta_minus: 0.40138738119374473
bezier:
  degree: 5
  coefficients:
    q31: [-0.8704708203625281, -1.0230014341253511, -0.21611213329337176, 0.20167623505367333, -0.1492108950560245, 0.051659539030685209]
    q32: [0.051659539030685209, -0.15690323803701775, 0.33236679418890941, -0.03462654619502626, -1.3590702687529062, -0.8704708203625281]
    q41: [0.30823897479675882, 0.44314317438529005, 0, 0, 1.8211208365967457e-19, 0.011055165071078793]
    q42: [0.011055165071078793, 0.20578924028064347, 1.119411109542771, 0.75591759108430823, 1.5654271628382621, 0.30823897479675882]
properties:
  dtheta_plus: 0.8645553517242216
  step_length: 0.59999999999999987
  step_duration: 1.2313268880457813
  speed: 0.48727921547482006
  max_abs_torque: 78.857718265054473
  min_normal_force_mg: 0.42827229246126536
  max_friction_ratio: 0.49999996852021567
  swing_clearance_mid: 0.14809777186310641
  cost_of_transport: 0.23077989866239915
  torque_cost: 1185.7028102514025
  zero_dynamics_eigenvalue: 0.47626247076908196
  impact_friction_ratio: 0.46444780365237887
  liftoff_velocity: 0.43220781058943414
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1185.7
  max_constraint_violation: 2.52578e-06
  feasible: true
  evaluations: 3796
  seconds: 0.944309
  nlopt_status: 3
  settings.step_length: 0.6
  settings.speed: free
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
  constraint.periodicity: -2.52578e-06
  constraint.eigenvalue: -0.423738
  constraint.phase_velocity: -2.12588
  constraint.torque_q31: -0.89077
  constraint.torque_q32: -0.723619
  constraint.torque_q41: -0.996206
  constraint.torque_q42: -0.955601
  constraint.normal_force: -0.228271
  constraint.friction+: 1.30815e-07
  constraint.friction-: -0.394062
  constraint.torso: -0.323789
  constraint.clearance: -0.119978
  constraint.clearance_mid: -1.96196
  constraint.swing_descent: -3.21371
  constraint.impact_friction+: -0.874709
  constraint.impact_friction-: -0.0322442
  constraint.liftoff: -0.245862
  constraint.speed_min: -0.624288
