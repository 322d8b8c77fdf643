format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33707888075662168
  theta_minus: 0.24786476450197528
bezier:
  degree: 5
  coefficients:
    q31: [-0.9628740482968039, -1.0604593164253313, -0.41874806089743671, 0.33853919723168313, -0.19083475422549723, -0.14157016976605866]
    q32: [-0.14157016976605866, -0.33491205750205499, -0.13075409369528732, -0.7406784507595825, -1.5, -0.9628740482968039]
    q41: [0.56875864977350454, 0.614719099035128, 3.7313086644212932e-17, 7.9653132176798235e-16, 3.7495232639154484e-18, 0.096038183229207999]
    q42: [0.096038183229207999, 0.30144869622811155, 1.8, 1.7999999999999998, 1.8, 0.56875864977350454]
properties:
  dtheta_plus: 0.71279642947011534
  step_length: 0.4499999999999999
  step_height: 0.050000000000000003
  step_duration: 1.2867767852947098
  speed: 0.34971100282706502
  max_abs_torque: 58.047578334580827
  min_normal_force_mg: 0.94218980582646561
  max_friction_ratio: 0.3708440055310393
  swing_clearance_mid: 0.2311758998735296
  cost_of_transport: 0.34614548398463485
  torque_cost: 2194.7473552666502
  zero_dynamics_eigenvalue: 0.56348949686649197
  impact_friction_ratio: 0.26836137397891746
  liftoff_velocity: 0.29524702823429899
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2194.74
  max_constraint_violation: 2.61409e-06
  feasible: true
  evaluations: 581
  seconds: 0.0925978
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.05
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
  constraint.periodicity: -2.61409e-06
  constraint.eigenvalue: -0.336511
  constraint.phase_velocity: -0.54855
  constraint.torque_q31: -0.853135
  constraint.torque_q32: -0.926146
  constraint.torque_q41: -0.898597
  constraint.torque_q42: -0.978087
  constraint.normal_force: -0.742189
  constraint.friction+: -0.121689
  constraint.friction-: -0.422051
  constraint.torso: -0.335175
  constraint.reach: -0.4
  constraint.clearance: -1.69147e-08
  constraint.corner_current_back: -4.34165
  constraint.corner_target_near: -0.00352109
  constraint.clearance_mid: -3.62352
  constraint.swing_descent: -10.9834
  constraint.impact_friction+: -0.742104
  constraint.impact_friction-: -0.223723
  constraint.liftoff: -0.266645
  constraint.speed_min: -0.165732
