# RABBIT, the 32 kg planar five-link biped (Westervelt, Grizzle, Chevallereau, Choi, Morris, "Feedback Control
# of Dynamic Bipedal Robot Locomotion", CRC 2007; the same numbers as FROST's five_link_walker.urdf).
# Units SI. Every key is required; unknown keys are errors. Meaning of each key: docs/model.md.
name: rabbit
gravity: 9.81            # m/s^2, along -z
links:
  torso:                 # hip to torso top
    mass: 12.0           # kg
    length: 0.63         # m
    inertia: 1.33        # kg m^2, about the link's own COM
    com: 0.24            # m from the hip along the torso
  femur:                 # hip to knee (two of them)
    mass: 6.8
    length: 0.40
    inertia: 0.47
    com: 0.11            # m from the hip along the femur
  tibia:                 # knee to point foot (two of them)
    mass: 3.2
    length: 0.40
    inertia: 0.20
    com: 0.24            # m from the knee along the tibia
actuators:               # both hips and both knees
  gear_ratio: 50
  rotor_inertia: 3.32e-4 # kg m^2, motor side; reflected: gear_ratio^2 * rotor_inertia = 0.83 kg m^2
