name: x
gravity: fast
links: {}
actuators: {}
