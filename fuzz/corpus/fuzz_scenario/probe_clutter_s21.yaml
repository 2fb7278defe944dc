# Random clutter at 12 % (training tops out at 10 %), a goal 12 m away with one intermediate waypoint.
name: probe_clutter_s21
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[6.0, 2.0], [12.0, -1.0]]
random_obstacles: {density: 0.12, seed: 21, region: [1.5, -6.0, 14.0, 6.0], size: [1.0, 1.5], height: 1.0}
