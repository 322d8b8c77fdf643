format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33846527177748187
  theta_minus: 0.50308729947349906
bezier:
  degree: 5
  coefficients:
    q31: [-0.70290055882700431, -0.798427678928747, -0.13153934933815731, 0.04095229425104404, 0.041089959180939405, 0.22987088777108128]
    q32: [0.22987088777108128, 0.022066898130704116, 0.58502991416451244, -0.81366370876642469, -1.0417460454983849, -0.70290055882700431]
    q41: [0.19973389004041989, 0.2898633050934078, 1.0882430490394995e-16, 0, 5.753979090476714e-15, 0.017296139346210659]
    q42: [0.017296139346210659, 0.25297465308860978, 0.16777879129004411, 1.7999999999999825, 1.2103863627638367, 0.19973389004041989]
properties:
  dtheta_plus: 0.97647097591359677
  step_length: 0.64999999999999991
  step_height: -0.050000000000000003
  step_duration: 1.0275813952143547
  speed: 0.6325532975073076
  max_abs_torque: 30.548730572789857
  min_normal_force_mg: 0.45889146470140513
  max_friction_ratio: 0.50001348756862207
  swing_clearance_mid: 0.12502204155186164
  cost_of_transport: 0.13494585521724323
  torque_cost: 386.45990340033541
  zero_dynamics_eigenvalue: 0.41884082864425537
  impact_friction_ratio: 0.47458063435369807
  liftoff_velocity: 0.5307881324038819
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 386.461
  max_constraint_violation: 6.22925e-06
  feasible: true
  evaluations: 714
  seconds: 0.170876
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: 1.04732e-06
  constraint.eigenvalue: -0.481159
  constraint.phase_velocity: -5.60358
  constraint.torque_q31: -0.958523
  constraint.torque_q32: -0.976141
  constraint.torque_q41: -0.998102
  constraint.torque_q42: -0.996047
  constraint.normal_force: -0.258892
  constraint.friction+: 6.22925e-06
  constraint.friction-: -0.321629
  constraint.torso: -0.452972
  constraint.clearance: 1.5826e-06
  constraint.corner_previous_front: -0.54162
  constraint.corner_current_front: -1.65971
  constraint.clearance_mid: -1.50044
  constraint.swing_descent: -2.04725
  constraint.impact_friction+: -0.88046
  constraint.impact_friction-: -0.0229645
  constraint.liftoff: -0.263122
  constraint.speed_min: -1.1085
