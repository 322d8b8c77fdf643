name: r
gravity: 1e-300
links:
  torso: {mass: 1e300, length: 1e-300, inertia: 0, com: 0}
  femur: {mass: 5e-324, length: 1e308, inertia: 1e308, com: 1e308}
  tibia: {mass: 3.2, length: 0.4, inertia: 0.2, com: 0.4}
actuators: {gear_ratio: 1e200, rotor_inertia: 1e200}
