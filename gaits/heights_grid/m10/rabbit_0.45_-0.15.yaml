format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12292778988306588
  theta_minus: 0.50140876390065547
bezier:
  degree: 5
  coefficients:
    q31: [-0.085677215123327238, 0.13307161683763044, -0.0068903575277610941, 0.27136859237485544, 0.1869383118720889, 0.18846309737001701]
    q32: [0.18846309737001701, 0.08284659739211464, -0.65735165781672167, -0.53827847537835627, -0.37077700520073614, -0.085677215123327238]
    q41: [0.12684724434956585, -0.092603285202108754, 0, 0.12839546015666936, 0.55037244871449031, 0.82723972693032022]
    q42: [0.82723972693032022, 1.1898630787453217, 1.8, 1.8, 1.0540496093781153, 0.12684724434956585]
properties:
  dtheta_plus: 0.89093265042869563
  step_length: 0.45000000000000001
  step_height: -0.14999999999999999
  step_duration: 0.62714650268789995
  speed: 0.71753569233239101
  max_abs_torque: 23.13281336291308
  min_normal_force_mg: 0.19585241362724798
  max_friction_ratio: 0.28172076323314899
  swing_clearance_mid: 0.22951394292812033
  cost_of_transport: 0.23415118691912493
  torque_cost: 165.87608171418736
  zero_dynamics_eigenvalue: 0.29123172185301105
  impact_friction_ratio: 0.20187323018872769
  liftoff_velocity: 0.72135079883179909
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 165.875
  max_constraint_violation: 8.29195e-06
  feasible: true
  evaluations: 631
  seconds: 0.102128
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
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
  constraint.periodicity: -8.29195e-06
  constraint.eigenvalue: -0.608768
  constraint.phase_velocity: -9.56433
  constraint.torque_q31: -0.997186
  constraint.torque_q32: -0.989017
  constraint.torque_q41: -0.983159
  constraint.torque_q42: -0.976216
  constraint.normal_force: 4.21664e-06
  constraint.friction+: -0.0745581
  constraint.friction-: -0.11933
  constraint.torso: -0.83221
  constraint.reach: -0.4
  constraint.clearance: -1.30261e-07
  constraint.corner_previous_front: -0.088156
  constraint.corner_current_front: -3.57177
  constraint.clearance_mid: -3.59028
  constraint.swing_descent: -5.99753
  constraint.impact_friction+: -0.687994
  constraint.impact_friction-: -0.292232
  constraint.liftoff: -0.322486
  constraint.speed_min: -1.3918
