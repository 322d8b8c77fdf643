format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.097229364162644355
  theta_minus: 0.30984196014349596
bezier:
  degree: 5
  coefficients:
    q31: [-0.071360735334114106, 0.10041538796831442, -0.020782414305716305, 0.19529313135277204, 0.047418097056074741, -0.028900406575782939]
    q32: [-0.028900406575782939, -0.18414699325388903, -0.75072474794239663, -0.57371957652651251, -0.29109099374229269, -0.071360735334114106]
    q41: [0.11593375462822807, -0.079849550547350365, 5.8403914329919072e-20, 0.041711580522072488, 0.51484748596921348, 0.84515574572384633]
    q42: [0.84515574572384633, 1.2639284176960093, 1.8, 1.7181819227995156, 0.80530318145055269, 0.11593375462822807]
properties:
  dtheta_plus: 0.63921152018253558
  step_length: 0.29999999999999993
  step_height: -0.10000000000000001
  step_duration: 0.59677147449648282
  speed: 0.50270499315189376
  max_abs_torque: 21.711588194318729
  min_normal_force_mg: 0.19953988940905443
  max_friction_ratio: 0.22043162996162052
  swing_clearance_mid: 0.20951159854916754
  cost_of_transport: 0.23121274241463116
  torque_cost: 130.26596289051565
  zero_dynamics_eigenvalue: 0.35345384493750992
  impact_friction_ratio: 0.1579022327572325
  liftoff_velocity: 0.706414323577917
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 130.265
  max_constraint_violation: 4.03444e-06
  feasible: true
  evaluations: 2712
  seconds: 0.84777
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -4.03444e-06
  constraint.eigenvalue: -0.546546
  constraint.phase_velocity: -4.25754
  constraint.torque_q31: -0.999168
  constraint.torque_q32: -0.994912
  constraint.torque_q41: -0.979049
  constraint.torque_q42: -0.995891
  constraint.normal_force: 1.84978e-06
  constraint.friction+: -0.0676394
  constraint.friction-: -0.132124
  constraint.clearance: 3.86913e-13
  constraint.corner_previous_front: -0.278859
  constraint.corner_current_front: -2.71641
  constraint.clearance_mid: -3.19023
  constraint.swing_descent: -8.25564
  constraint.impact_friction+: -0.649851
  constraint.impact_friction-: -0.337911
  constraint.liftoff: -0.489682
