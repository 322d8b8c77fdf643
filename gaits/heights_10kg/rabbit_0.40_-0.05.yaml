format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16358397341212005
  theta_minus: 0.35118470388124184
bezier:
  degree: 5
  coefficients:
    q31: [-0.18128168669155667, 0.043606885665624234, 0.097343143173799246, 0.07032387976133582, 0.21208233855663425, 0.21407114148392759]
    q32: [0.21407114148392759, 0.099761955835049473, -0.3162299690519883, -0.8629796917138326, -0.49354691259677802, -0.18128168669155667]
    q41: [0.1481405812711627, -0.061014812854827322, 8.2196077201557305e-18, 0, 0.096823808850202669, 0.38697227950691798]
    q42: [0.38697227950691798, 0.81531708831642857, 1.8, 1.8, 0.98470816024235253, 0.1481405812711627]
properties:
  dtheta_plus: 0.98409656264230549
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 0.60866336056153703
  speed: 0.65717772075350556
  max_abs_torque: 10.93762307053675
  min_normal_force_mg: 0.20000036403818533
  max_friction_ratio: 0.50004145284445134
  swing_clearance_mid: 0.21275623524142986
  cost_of_transport: 0.13275231310340474
  torque_cost: 61.71142543424665
  zero_dynamics_eigenvalue: 0.48406157002188394
  impact_friction_ratio: 0.27322896345911046
  liftoff_velocity: 0.69493121528515212
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 61.7114
  max_constraint_violation: 8.23495e-06
  feasible: true
  evaluations: 834
  seconds: 0.27235
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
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
  constraint.periodicity: 4.16251e-07
  constraint.eigenvalue: -0.415938
  constraint.phase_velocity: -8.72185
  constraint.torque_q31: -0.998477
  constraint.torque_q32: -0.994683
  constraint.torque_q41: -0.999155
  constraint.torque_q42: -0.995696
  constraint.normal_force: -6.79883e-07
  constraint.friction+: 8.23495e-06
  constraint.friction-: -0.200009
  constraint.torso: -0.898831
  constraint.clearance: 7.16233e-07
  constraint.corner_previous_front: -0.500988
  constraint.corner_current_front: -3.01569
  constraint.clearance_mid: -3.25512
  constraint.swing_descent: -4.21458
  constraint.impact_friction+: -0.745888
  constraint.impact_friction-: -0.218753
  constraint.liftoff: -0.425492
