# Static obstacles of every IR-SIM shape (circle, rectangle, convex and
# concave polygons, a linestring) in the way of a circle swap of 8 robots.
world:
  height: 12
  width: 12
  step_time: 0.1
  sample_time: 0.1
  offset: [0, 0]
  collision_mode: 'stop'
  control_mode: 'auto'

robot:
  - number: 8
    distribution: {name: 'circle', radius: 5.0, center: [6, 6]}
    kinematics: {name: 'diff'}
    shape:
      - {name: 'circle', radius: 0.2}
    group_behavior: {name: 'nsb'}
    vel_min: [-1, -3]
    vel_max: [1, 3]
    goal_threshold: 0.15

obstacle:
  - shape: {name: 'circle', radius: 0.6}
    state: [6, 8.6, 0]
  - shape: {name: 'rectangle', length: 1.2, width: 0.6}
    state: [3.4, 8.6, 0.5]
  - shape: {name: 'polygon', vertices: [[7.6, 3.4], [8.6, 3.9], [8.3, 4.9], [7.3, 4.7]]}
    state: [0, 0, 0]  # vertices in world coordinates
  # Concave (an L), off every robot's straight path: a deep pocket, like
  # any, can hold a robot whose goal lies behind it (a reactive
  # controller's local minimum).
  - shape: {name: 'polygon', vertices: [[9.0, 7.0], [9.8, 7.0], [9.8, 7.3], [9.3, 7.3], [9.3, 7.8], [9.0, 7.8]]}
    state: [0, 0, 0]  # vertices in world coordinates
  # A bent linestring across a path, its pocket facing the robots from the right.
  - shape: {name: 'linestring', vertices: [[3.2, 5.3], [2.9, 6.0], [3.2, 6.7]]}
    state: [0, 0, 0]  # vertices in world coordinates
