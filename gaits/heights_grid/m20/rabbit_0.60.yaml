format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37600601518411692
  theta_minus: 0.39678312832005108
bezier:
  degree: 5
  coefficients:
    q31: [-0.83828006258301391, -0.95426521691391852, -0.1821715242823628, 0.12680445634467336, -0.26348690875234154, 0.031051180922180566]
    q32: [0.031051180922180566, -0.0068887785773143959, 0.42288549597612951, -0.24252244333332748, -1.3361534036497433, -0.83828006258301391]
    q41: [0.27108518167486778, 0.43512380975190967, 0, 0, 0.17491328891357211, 0.078000981672814898]
    q42: [0.078000981672814898, 0.032840448551817773, 1.0369612181291645, 1.0909093653819344, 1.4363473709418413, 0.27108518167486778]
properties:
  dtheta_plus: 0.90990084313561148
  step_length: 0.59999999999999998
  step_duration: 1.2118633256321492
  speed: 0.49510533680604579
  max_abs_torque: 84.384621742181395
  min_normal_force_mg: 0.46187922544630072
  max_friction_ratio: 0.49999996793606644
  swing_clearance_mid: 0.15550719016532405
  cost_of_transport: 0.24162688550572653
  torque_cost: 1420.5171341727471
  zero_dynamics_eigenvalue: 0.49687069047084342
  impact_friction_ratio: 0.46722226608317619
  liftoff_velocity: 0.44527039414132286
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1420.51
  max_constraint_violation: 2.55203e-06
  feasible: true
  evaluations: 2754
  seconds: 0.427969
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.55203e-06
  constraint.eigenvalue: -0.403129
  constraint.phase_velocity: -2.1355
  constraint.torque_q31: -0.863126
  constraint.torque_q32: -0.68352
  constraint.torque_q41: -0.995594
  constraint.torque_q42: -0.966457
  constraint.normal_force: -0.261877
  constraint.friction+: 1.81296e-07
  constraint.friction-: -0.430562
  constraint.torso: -0.384995
  constraint.reach: -0.4
  constraint.clearance: -0.0707702
  constraint.clearance_mid: -2.11014
  constraint.swing_descent: -2.46964
  constraint.impact_friction+: -0.876294
  constraint.impact_friction-: -0.0296963
  constraint.liftoff: -0.236348
  constraint.speed_min: -0.650374
