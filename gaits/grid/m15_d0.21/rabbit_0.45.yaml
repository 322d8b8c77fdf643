format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.272346534796577
  theta_minus: 0.30028827924222973
bezier:
  degree: 5
  coefficients:
    q31: [-0.53957524202844609, -0.38867308865233974, -0.12182979050034558, 0.082972937281564213, -0.022388070070007798, 0.14503325429471647]
    q32: [0.14503325429471647, 0.16466361883023953, 0.4340115570861296, -0.76771354402829084, -0.96792008790801431, -0.53957524202844609]
    q41: [0.25849854689898649, 0.14944075482226532, 2.5501424625114913e-20, 0, 1.4689016372355057e-19, 0.034551182330274814]
    q42: [0.034551182330274814, 0.15107406752004116, 5.0610902745172394e-17, 1.8, 1.2154406706348031, 0.25849854689898649]
properties:
  dtheta_plus: 0.93734062430824239
  step_length: 0.45000000000000007
  step_duration: 1.0053800047130841
  speed: 0.44759195318234057
  max_abs_torque: 27.920208813545553
  min_normal_force_mg: 0.86686171234644704
  max_friction_ratio: 0.43371386551479879
  swing_clearance_mid: 0.081319997288727186
  cost_of_transport: 0.16502643360663308
  torque_cost: 330.42711545281645
  zero_dynamics_eigenvalue: 0.62971724708453769
  impact_friction_ratio: 0.36017004166052052
  liftoff_velocity: 0.43663133656766989
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.21 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 330.425
  max_constraint_violation: 3.15011e-06
  feasible: true
  evaluations: 516
  seconds: 0.255869
  nlopt_status: 3
  settings.step_length: 0.45
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.15011e-06
  constraint.eigenvalue: -0.270283
  constraint.phase_velocity: -2.00945
  constraint.torque_q31: -0.965354
  constraint.torque_q32: -0.967674
  constraint.torque_q41: -0.990278
  constraint.torque_q42: -0.99079
  constraint.normal_force: -0.666859
  constraint.friction+: -0.144146
  constraint.friction-: -0.520742
  constraint.clearance: -0.0279513
  constraint.clearance_mid: -0.6264
  constraint.swing_descent: -3.29347
  constraint.impact_friction+: -0.903363
  constraint.impact_friction-: -0.225641
  constraint.liftoff: -0.309055
