format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.092767006304066951
  theta_minus: 0.50112398527935731
bezier:
  degree: 5
  coefficients:
    q31: [-0.023909217483508494, 0.17237557259210992, -0.04221439610508769, 0.33008057638174698, 0.12674610896514579, 0.070674773485414871]
    q32: [0.070674773485414871, -0.096421175064224762, -0.82667375831048118, -0.30640800914847249, -0.2801392616111672, -0.023909217483508494]
    q41: [0.11750350704328333, -0.18261322315628709, 8.1001879859936949e-17, 0.29262685449050591, 0.80565924166494185, 1.1161175082722852]
    q42: [1.1161175082722852, 1.5067043565638882, 1.8, 1.8, 1.1044062757672555, 0.11750350704328333]
properties:
  dtheta_plus: 0.6140304731843419
  step_length: 0.40000000000000008
  step_height: -0.20000000000000001
  step_duration: 0.70564216158190984
  speed: 0.56685955258580267
  max_abs_torque: 31.791440194258399
  min_normal_force_mg: 0.1999522299876863
  max_friction_ratio: 0.24943982519717151
  swing_clearance_mid: 0.24275164405177735
  cost_of_transport: 0.37757707679769353
  torque_cost: 333.17121571805063
  zero_dynamics_eigenvalue: 0.21747841345294497
  impact_friction_ratio: 0.15018718767719164
  liftoff_velocity: 0.62661282680417063
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 333.171
  max_constraint_violation: 6.30802e-06
  feasible: true
  evaluations: 765
  seconds: 0.125732
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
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
  constraint.periodicity: -2.28691e-06
  constraint.eigenvalue: -0.682522
  constraint.phase_velocity: -4.55322
  constraint.torque_q31: -0.9924
  constraint.torque_q32: -0.990613
  constraint.torque_q41: -0.987678
  constraint.torque_q42: -0.95508
  constraint.normal_force: 6.30802e-06
  constraint.friction+: -0.105159
  constraint.friction-: -0.0533737
  constraint.torso: -0.76823
  constraint.reach: -0.4
  constraint.clearance: -1.16137e-06
  constraint.corner_previous_front: -0.109108
  constraint.corner_current_front: -3.71161
  constraint.clearance_mid: -3.85503
  constraint.swing_descent: -7.70366
  constraint.impact_friction+: -0.642976
  constraint.impact_friction-: -0.345933
  constraint.liftoff: -0.282493
  constraint.speed_min: -0.889535
