format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27013144082336193
  theta_minus: 0.53420435735518557
bezier:
  degree: 5
  coefficients:
    q31: [-0.17634843909561917, -0.76614087175475609, 0.41612366260930878, 0.64560190099005477, 0.22316934360007115, 0.092837392503332589]
    q32: [0.092837392503332589, -0.66207822546633732, -0.4269713412746326, -0.499096517591952, -0.27701764556168834, -0.17634843909561917]
    q41: [0.1232596527566916, -0.13111796861463682, 0.094777650162628332, 0.56141306036794658, 1.0168170713049838, 1.1935595859158832]
    q42: [1.1935595859158832, 1.2471779513286729, 1.7999564560596031, 1.6167821073299371, 0.53763333531781665, 0.1232596527566916]
properties:
  dtheta_plus: 0.47628936491443896
  step_length: 0.55000000000000004
  step_height: -0.20000000000000001
  step_duration: 1.5362322072464112
  speed: 0.35801879260547242
  max_abs_torque: 80.353793481048655
  min_normal_force_mg: 0.89375710288005195
  max_friction_ratio: 0.43366475003396565
  swing_clearance_mid: 0.16415419966115125
  cost_of_transport: 0.4752285835949806
  torque_cost: 4308.8940862670079
  zero_dynamics_eigenvalue: 0.43902901608984041
  impact_friction_ratio: 0.20493746760117346
  liftoff_velocity: 0.29945749213718398
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4308.88
  max_constraint_violation: 5.71017e-06
  feasible: true
  evaluations: 3927
  seconds: 0.978058
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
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
  constraint.periodicity: -4.70995e-06
  constraint.eigenvalue: -0.460971
  constraint.phase_velocity: -0.301179
  constraint.torque_q31: -0.876328
  constraint.torque_q32: -0.991391
  constraint.torque_q41: -0.714371
  constraint.torque_q42: -0.997867
  constraint.normal_force: -0.693757
  constraint.friction+: -0.062022
  constraint.friction-: -0.394259
  constraint.torso: -0.313051
  constraint.contact_pull: 5.71017e-06
  constraint.reach: -0.4
  constraint.clearance: 1.57735e-10
  constraint.corner_previous_front: 3.00853e-09
  constraint.corner_current_front: -3.40074
  constraint.clearance_mid: -2.28308
  constraint.swing_descent: -6.38214
  constraint.touchdown_forward: 9.93466e-10
  constraint.impact_friction+: -0.690585
  constraint.impact_friction-: -0.289055
  constraint.liftoff: -0.173018
  constraint.speed_min: -0.193514
