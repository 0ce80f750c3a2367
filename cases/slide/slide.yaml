# A uniform inviscid stream over a flat bed (cases/slide/README.md): water 0.02 m deep enters at
# 1 m/s through an inlet, slides 0.55 m over a single-layer bed and leaves through an outlet.
# Without viscosity and with a hydrostatic pressure the uniform stream is an exact steady
# solution: every layer must keep the inflow speed. A layer that slows down is friction made
# by the scheme. The scheme is the spillway's (cases/spillway/spillway.yaml; the same speed,
# about 1 m/s, as the flow over the crest), with the viscosity off. Since 2026-12-25 (session
# 14) that includes gamma_walls, gamma_surface false and negative pressures kept; the case of
# that morning (clamp, the other two at their defaults) braked the bed layer to 0.35 U
# (cases/slide/README.md).
name: slide
spacing: 0.002              # depth / l0 = 10
physics:
  density: 1000.0
  viscosity: 0.0
  gravity: [0.0, -9.81]
scheme:
  preset: single-layer
  kernel: wendland
  xsph_eps: 0.0
  collision: 0.2
  relaxation: 0.3
  pressure_blend: 0.8
  gamma_walls: true
  gamma_surface: false
  negative_pressure: keep
time:
  end: 1.0
  courant: 0.2
  dt_max: 0.0005
initial:
  pressure: hydrostatic
geometry:
  fluid:
    # the stream at t = 0, already moving at the inflow speed
    - type: box
      min: [0.0, 0.0]
      max: [0.5, 0.02]
      velocity: [1.0, 0.0]
  walls:
    # the bed from under the inlet rows to past the outlet; surface at y = 0, row l0/2 below
    - name: bed
      type: polyline
      points: [[-0.03, 0.0], [0.6, 0.0]]
      fluid_side: left
      offset: 0.5
    # above the inlet: keeps the water from flowing back over the inlet rows
    - name: headwall
      type: polyline
      points: [[0.0, 0.06], [0.0, 0.022]]
      fluid_side: left
      offset: 0.5
  inlets:
    - a: [0.0, 0.02]
      b: [0.0, 0.0]
      velocity: 1.0
      rows: 4
  outlets:
    - type: segment
      a: [0.55, 0.0]
      b: [0.55, 0.1]
output:
  interval: 0.02
probes:
  every: 1
  list:
    - {name: q_in, type: discharge, a: [0.05, 0.0], b: [0.05, 0.1], window: 0.1}
    - {name: q_out, type: discharge, a: [0.45, 0.0], b: [0.45, 0.1], window: 0.1}
    - {name: depth, type: depth, x: [0.05, 0.25, 0.45], bed: 0.0}
solver:
  ksp_type: cg
  pc_type: hypre
  rtol: 1.0e-8
