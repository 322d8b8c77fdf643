format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15677915457628766
  theta_minus: 0.26874582265405317
bezier:
  degree: 5
  coefficients:
    q31: [-0.14784767264678311, -0.27541314901438663, 0.070130451076926184, 0.075252596262669766, -0.11855085659075631, -0.23594676172422635]
    q32: [-0.23594676172422635, -0.59361948996300407, -1.2743723572830929, -0.78100016195980082, -0.41705822124463315, -0.14784767264678311]
    q41: [0.1690812482214625, -0.024368768062763696, 0.0075243612738226575, 0.53519559568538777, 0.93485991136615099, 1.1963293808370306]
    q42: [1.1963293808370306, 1.457524781163916, 1.8, 1.4850047045316319, 0.74525586050754744, 0.1690812482214625]
properties:
  dtheta_plus: 0.31393823881416499
  step_length: 0.29999999999999999
  step_height: -0.14999999999999999
  step_duration: 0.99999393824281613
  speed: 0.3000018185381787
  max_abs_torque: 89.864369625167114
  min_normal_force_mg: 1.1089875430364444
  max_friction_ratio: 0.15766617357496301
  swing_clearance_mid: 0.18979490003891247
  cost_of_transport: 0.81377531984363527
  torque_cost: 5848.1973835122444
  zero_dynamics_eigenvalue: 0.46940535549857981
  impact_friction_ratio: 0.080912792220169588
  liftoff_velocity: 0.32542567625835805
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5848.2
  max_constraint_violation: 3.05233e-06
  feasible: true
  evaluations: 4147
  seconds: 1.12634
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.15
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
  constraint.periodicity: 1.11561e-06
  constraint.eigenvalue: -0.430595
  constraint.phase_velocity: -0.91589
  constraint.torque_q31: -0.951856
  constraint.torque_q32: -0.98732
  constraint.torque_q41: -0.6437
  constraint.torque_q42: -0.998762
  constraint.normal_force: -0.90934
  constraint.friction+: -0.395159
  constraint.friction-: -0.604751
  constraint.torso: -0.743315
  constraint.contact_pull: 3.05122e-06
  constraint.reach: -0.35997
  constraint.clearance: -2.44077e-07
  constraint.corner_previous_front: -1.29558e-07
  constraint.corner_current_front: -3.8899
  constraint.clearance_mid: -2.7959
  constraint.swing_descent: -10.4595
  constraint.touchdown_forward: 3.05233e-06
  constraint.impact_friction+: -0.57902
  constraint.impact_friction-: -0.417722
  constraint.liftoff: -0.322003
  constraint.speed_min: -2.5326e-06
