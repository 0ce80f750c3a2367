# Steady flow over a WES standard ogee spillway (METHOD.md sections 7 and 8.3; issue 5): design
# head Hd = 0.0508 m, vertical upstream face, USACE three-arc upstream quadrant, downstream crest
# x^1.85 = 2 Hd^0.85 y, straight chute at 60 degrees, toe arc into a horizontal bed. Water enters
# through an inlet at 0.1025 m/s and leaves through an outlet downstream of the toe; it starts at
# rest, 0.0508 m above the crest. Single-layer walls, Wendland kernel.
#
# The paper gives no spillway height P. P = 3.8 Hd = 0.19304 m makes the inflow q = U (P + Hd)
# = 0.024994 m^2/s the design discharge C Hd^1.5 with C = 2.183 m^0.5/s (the standard C ~ 2.2),
# and the inflow depth 4.8 Hd a whole number of spacings at Hd/l0 = 10, 15, 20, 25, 30, 40, so
# the inlet rows continue the reservoir's lattice (cases/spillway/README.md derives this).
#
# Crest axis at x = 0, bed at y = 0, apex at y = P. The walls are given by their surfaces; the
# particle rows lie l0/2 behind them (`offset: 0.5` on the polyline; `row_offset` = l0/2 in metres
# for the generator, which does not know l0: change it with the spacing, README "Resolutions").
name: spillway
spacing: 0.00508            # Hd / l0 = 10 (quick); see README for Hd / l0 = 15, 20, 30
physics:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, -9.81]
scheme:
  # The single-layer preset without its XSPH, with collisions, a smaller relaxation, the
  # density-invariance term on the wall particles too and not next to the free surface, and
  # negative pressures kept
  # (cases/spillway/README.md, "Measured 2026-12-24" and "The suction under the free surface"):
  # - xsph_eps 0: the preset's XSPH (0.05) raises the reservoir's level for the same discharge
  #   and gives C = 1.66-1.77 instead of 2.01-2.03 (Hd/l0 = 10-15);
  # - collision 0.2 keeps the toe jet together without it (it blows up at 0.5 s otherwise);
  # - relaxation 0.3 (the preset's 0.5) and pressure_blend 0.8: at Hd/l0 = 15 and 20 the
  #   reservoir's pressure flipped between 0 and 2-5 times hydrostatic on alternate steps with
  #   0.5, and at Hd/l0 = 20 from 2.5 s on with 0.3 alone; blending the solved pressure with
  #   the last step's damps that alternation (0.5 damps it more but rings after the start:
  #   -32 % at the t = 0.01 s hydrostatic check);
  # - gamma_walls true: without the density-invariance term on the wall particles the
  #   PND-difference source brakes the layer along the wall (cases/slide: 0.35 U at the bed);
  # - gamma_surface false and negative_pressure keep: the density-invariance term read the PND
  #   deficit of the rows next to the free surface as expansion and sucked them down; in the
  #   thin nappe that was all of it (-0.18 to -0.59 rho g Hd along the crest with pressures
  #   kept). Without the term there, clamping only dilates the nappe and lowers C (2.044
  #   against 2.089 at Hd/l0 = 10).
  # The reservoir's pressure then carries a global mode of 8-12 % rms at 10-100 Hz (right in
  # the time mean); --set scheme.xsph_eps=0.005 brings it to 3 % at C 5 % lower (measured with
  # the scheme of 2026-12-24).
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
  end: 4.0
  courant: 0.2
  dt_max: 0.0005
initial:
  pressure: hydrostatic
geometry:
  fluid:
    # the reservoir at rest: from the inlet to the face surface x_f = -0.2818 Hd (8 Hd long), up
    # to 0.0508 m above the crest (4.8 Hd above the bed)
    - type: box
      min: [-0.42071544, 0.0]
      max: [-0.01431544, 0.24384]
  walls:
    - name: spillway
      type: generator
      generator: wes_ogee
      params:
        design_head: 0.0508
        height: 0.19304       # P = 3.8 Hd
        crest_x: 0.0
        bed_y: 0.0
        chute_angle: 60.0
        toe_radius: 0.0508    # Hd
        arcs: 3
        start_x: -0.46        # the upstream bed starts 0.039 m behind the inlet (under its rows)
        heel_radius: 0.0      # sharp heel: the face is vertical from the bed
        end_x: 0.42           # the downstream bed runs 0.03 m past the outlet
        row_offset: 0.00254   # l0 / 2
      fluid_side: left
    # above the inlet: keeps the reservoir from flowing back over the inlet rows when its level
    # rises during the start-up (as in cases/channel); surface at the inlet's x, row l0/2 behind
    - name: headwall
      type: polyline
      points: [[-0.42071544, 0.34544], [-0.42071544, 0.24638]]
      fluid_side: left
      offset: 0.5
  inlets:
    # 4.8 Hd deep, from the water line down to the bed; fluid enters on the left of a -> b (+x)
    - a: [-0.42071544, 0.24384]
      b: [-0.42071544, 0.0]
      velocity: 0.1025
      rows: 4
  outlets:
    # 4 Hd downstream of the toe's end (x = 0.1896 m); particles crossing to the right leave
    - type: segment
      a: [0.39, 0.0]
      b: [0.39, 0.1]
output:
  interval: 0.05
probes:
  every: 1
  list:
    # total head above the crest level (water surface + l0/2 - P), 3, 3.5 and 4 Hd upstream
    - {name: head, type: head, x: [-0.1524, -0.1778, -0.2032], datum: 0.19304}
    # discharge per unit width through vertical sections (crossings to the right of a -> b)
    - {name: q_reservoir, type: discharge, a: [-0.3048, 0.0], b: [-0.3048, 0.3], window: 0.2}
    - {name: q_crest, type: discharge, a: [0.0, 0.19304], b: [0.0, 0.3], window: 0.2}
    - {name: q_outlet, type: discharge, a: [0.37, 0.0], b: [0.37, 0.1], window: 0.2}
    # pressure on the crest surface at x / Hd = -0.25, -0.1, 0, 0.25, 0.5, 1, 1.5, 2
    - name: crest
      type: pressure
      points: [[-0.0127, 0.188914], [-0.00508, 0.192527], [0.0, 0.19304], [0.0127, 0.191086],
               [0.0254, 0.185994], [0.0508, 0.16764], [0.0762, 0.139262], [0.1016, 0.101473]]
    # hydrostatic check (t = 0.01 s) and injection pulses: reservoir bed, 1 Hd above it
    - {name: reservoir, type: pressure, point: [-0.3048, 0.0508]}
    - {name: near_inlet, type: pressure, point: [-0.39, 0.0508]}
    # water-surface elevation above the bed at stations x / Hd = -3, -1, -0.5, 0, 0.5, 1, 1.5,
    # 2 (crest), 2.5 (chute), 3.3 (toe), 5, 7 (downstream bed); depth = elevation - profile
    - name: surface
      type: depth
      x: [-0.1524, -0.0508, -0.0254, 0.0, 0.0254, 0.0508, 0.0762, 0.1016, 0.127, 0.16764,
          0.254, 0.3556]
      bed: 0.0
# summary.json `spillway` (README "Probes"): level h = mean of the head stations over the last
# second of the run, q = the mean outlet discharge, V = q / (h + P) with P the wall's `height`,
# He = h + V^2 / (2 g), C = q / He^1.5; `window: [t0, t1]` sets another averaging window
spillway:
  head_probe: head
  discharge_probe: q_outlet
solver:
  ksp_type: cg
  pc_type: hypre
  rtol: 1.0e-8
