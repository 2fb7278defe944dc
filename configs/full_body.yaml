# The full-body world: configs/paper.yaml with two changes. `locomotion.model: full_body` swaps the
# reduced-order bases for two 12-joint quadrupeds; physics runs at 200 Hz (policy 50 Hz, high level 20 Hz).
base: paper.yaml

sim:
  dt: 0.005              # 200 Hz physics, 10 steps per decision (paper.yaml: 0.01)

locomotion:
  model: full_body       # two legged robots and the bar (paper.yaml: reduced_order)
