# Motion Doodles tunables. Every value has a comment saying what it does and where it
# comes from. Distances are screen pixels, times seconds, angles degrees.
# Loaded once by doodles/config.py into frozen dataclasses; an unknown, mistyped or
# out-of-range key is an error naming this file and the key (the ranges:
# doodles/config.py SETTING_LIMITS, mostly from the unit a name ends in).

sketch:
  # --- which analyser reads the strokes (issue 14) ---
  analyser: rules                 # rules: the thresholds below (thesis 4.2, decision by decision);
                                  # parse: candidates, scored spans and one best parse of the stroke
                                  # (doodles/sketch/span_parse.py; weights in analyser-model.yaml)
  parse_commit_margin: 60.0       # parse: a gesture is handed to the character once every reading
                                  # scoring within this much of the best agrees on it (larger: later,
                                  # and fewer early readings that the rest of the stroke would change)
  # --- point filter (thesis 4.2: drop points too close to the previous one) ---
  min_point_distance_px: 2.0      # raw points closer than this to the last kept point are jitter
  resample_spacing_px: 3.0        # geometry is measured on points this far apart along the pen path,
                                  # so 60 Hz and 200 Hz input, slow and fast, look the same
  # --- rough segmentation (thesis 4.2.2: split where the pen turns up<->down) ---
  vertical_hysteresis_px: 7.0     # the pen must come back this far before a turn counts (tremor and
                                  # wobble reach 2-3 px each way; the smallest step is ~20 px tall)
  # --- corner detection (thesis 4.2.3, IPAN99 inscribed triangle) ---
  corner_d_min_px: 8.0            # shortest triangle side: shorter sides see tremor as corners
  corner_d_max_px: 30.0           # longest triangle side at small sizes
  corner_d_max_ratio: 0.12        # ...and at large sizes a fraction of the rough segment's length,
                                  # so a big, slowly drawn hat still has corners
  corner_alpha_max_deg: 140.0     # an inscribed angle at most this sharp is a corner candidate
  corner_cusp_deg: 100.0          # ...or a reversal this sharp that wider arms do not see grow
  corner_ruled_min_deg: 36.0      # ...or, between two ruler-straight arms, a bend of at least this
  corner_sharp_deg: 120.0         # a candidate this sharp (a cusp: moonwalk, hat drawn fast) is kept
                                  # whatever the pen speed (the thesis's weak spot, 6.3)
  corner_speed_ratio: 0.6         # thesis 4.2.3: other candidates are kept only where the pen was slower
                                  # than this fraction of the local mean speed (thesis: ~0.3; children's
                                  # mice slow down less, and the shape test above already rejects noise)
  corner_speed_window_px: 90.0    # the local mean speed is taken over this much pen path either side
  corner_min_part_px: 6.0         # a corner closer than this to a segment end is ignored (shorter hooks
                                  # are cut off and then dropped by the hook filter below)
  corner_footfall_min_deg: 20.0   # a footfall: a bend this shallow is a corner where the pen came down to
                                  # the ground and all but stopped (an arc's gentle fall into a line,
                                  # thesis Figure 6.16), when the point is no higher than its arms' ends
  corner_footfall_low_px: 2.0     # ...by more than this (tremor)
  corner_footfall_drop_px: 12.0   # ...and at least this far below the top the fall began at (a swipe's
                                  # wobble is no step)
  corner_footfall_speed_ratio: 0.35  # ...and the pen moved slower than this fraction of the local mean
  hook_max_px: 30.0               # a token shorter than this...
  hook_ratio: 0.25                # ...and than this fraction of its neighbours is a hook (a finger
                                  # landing, a wobble at a spike's tip): dropped
  hook_end_max_px: 16.0           # at the stroke's two ends a hook is shorter than this (finger M's
  hook_end_ratio: 0.08            # lead-ins: 3-15 px) or than this fraction of its long neighbour
  hook_min_px: 10.0               # a token shorter than this beside any neighbour is a hook too
  hook_top_ratio: 0.1             # a flat piece between a climb and a fall is a hook only when shorter
                                  # than this fraction of both (finger M tips: ~0.05; narrow hat tops 0.15+)
  hook_side_min_px: 15.0          # a steep token at least this tall beside a flat one is a low hat's side,
                                  # never a hook, however long the flat top
  lead_min_deg: 55.0              # a line this steep down at pen-down (or up at pen-up) only brings the
                                  # pen to the ground (or away): no move
  lead_tail_max_px: 30.0          # a flat tail shorter than this at pen-up after a loop is the pen running
                                  # out of the loop's fall, not a shuffle step
  line_min_px: 10.0               # a straight token shorter than this makes no line gesture on its own
  sweep_turn_max_deg: 60.0        # a stroke that is one curved token turning no more than this...
  sweep_min_px: 100.0             # ...and at least this long is a line: a swipe (thesis 4.2.5 has no
                                  # gesture for a lone curve; the real finger swipes bow 40-60 deg)
  # --- linear / curved (thesis 4.2.3, [Sez2001]) ---
  linear_ratio_max: 1.025         # arclength / chord at most this is a straight segment (thesis value)
  linear_offset_px: 3.5           # ...and so is one that never strays from its chord by more than this
  linear_offset_ratio: 0.05       # or this fraction of the chord: a wobbly line is long but not bent
                                  # (a curve with this offset has a ratio of only 1.007)
  straight_turn_max_deg: 20.0     # ...and so is one whose tangent turns no more than this overall
  straight_turn_offset_ratio: 0.1 # ...while staying within this fraction of its chord (no S-bend)
  flat_offset_px: 6.0             # a flat (h) piece is straight if it strays from its chord at most
  flat_offset_ratio: 0.08         # this far, or this fraction of the chord: a wobbly line on the ground
  flat_merge_offset_px: 6.0       # two flat pieces merge into one line unless they stray from their
  flat_merge_offset_ratio: 0.12   # common chord by more than this, and this share of it: then they
                                  # are a low, long arc (climb and fall both under bin_h_max_deg)
  linearity_step_px: 9.0          # arclength is measured on points at least this far apart, and on at
  linearity_pieces: 8.0           # most this many pieces, so tremor does not add length (1 px of jitter
                                  # every 3 px would add 5 %; a wobble of 3 px over 200 px adds 1.4 %)
  # --- merging and pauses (thesis 4.2.3 special steps) ---
  end_trim_px: 9.0                # turning is measured without this much at the stroke's two ends: a
                                  # flick of the pen at pen-down or pen-up turns it round in a few px
  composite_turn_max_deg: 25.0    # a curved piece turning less than this overall (a curve's half
  composite_line_min_px: 25.0     # turns 45+) is cut at the end of a flat straight end this long
  composite_head_min_px: 60.0     # a piece that turns more is cut only at a flat straight end this long
  composite_head_ratio: 0.5       # ...and at least this share of the piece (a line run into an l's climb)
  merge_angle_deg: 20.0           # neighbouring straight segments whose directions differ less are one
  pause_s: 0.18                   # the pen resting (moving < min_point_distance_px) this long is a pause;
                                  # pauses split straight segments (shuffle steps, thesis 6.1.4)
  rest_radius_px: 5.0             # ...as is the pen staying this close to one spot that long while it
                                  # still reports (a finger's jitter on glass)
  rest_max_s: 5.0                 # a stroke's rests (pauses) together last at most this much longer than
                                  # pause_s each: later rests count as bare pauses, an hour's rest as this
                                  # (drawing time is motion time, thesis 4.3.2, but an hour with the pen
                                  # down is no hour of standing still); also the longest wait between
                                  # two strokes of a session (doodles/sketch/clock.py)
  # --- tokens (thesis 4.2.4, Figure 4.5): undirected slope bins for straight tokens ---
  bin_h_max_deg: 25.0             # theta < this or > 180 - this: h (horizontal)
  bin_g_min_deg: 65.0             # theta in [this, 180 - this]: g (vertical); between h and g: e (/) or f (\)
  # --- gestures (thesis 4.2.5) ---
  loop_turn_min_deg: 245.0        # thesis: an up-loop needs a self-intersection or this much net turning
  loop_curl_min_deg: 180.0        # under a down-loop the fall and the next climb curl round together
                                  # at least this much, half a turn (a walk's valley turns the other way)
  loop_flat_max: 0.125            # ...and no more than this share of that goes straight back along the
  flat_heading_deg: 18.0          # ground (within this heading): a perfect circle's bottom is already
                                  # 2 x 18 / 360 = 0.1 of it; moonwalks' drags measured 0.142-0.49
  loop_aloft_min: 0.2             # ...but a flat stretch this far up the fall (of the height from the
  loop_aloft_flat_max: 0.2        # climb's foot to the top) is a loop's bottom in the air, up to this share
                                  # (moonwalks' drags lie within 0.16 of the ground; loops' 0.23-0.5)
  loop_back_min_px: 8.0           # under a down-loop the pen goes back at least this far...
  loop_back_min_ratio: 0.15       # ...and this share of the fall's height (loops: 0.18 and up; the pen
                                  # overshooting a footfall between two steep steps: <= 6 px, 0.13)
  loop_entry_slack_px: 2.0        # the climb out of a loop's bottom may start up to this far forwards
                                  # (a slanted loop's lowest point) if the fall into it went back far
                                  # enough (loop_back_min_*); a walk's next step is ruled out at once
  cusp_deg: 100.0                 # ...counting no turn sharper than this between two 9 px pieces (a
                                  # reversal, as at a moonwalk's drag; a loop curls, it does not reverse)
  spike_side_bow_max: 0.085       # a spike's sides bow from their chords by at most this fraction
                                  # (fitted; corpus spikes: 95 % <= 0.076, arcs' halves: 95 % >= 0.088)
  spike_ruled_bow_max: 0.03       # sides this straight make a spike with any tip (arcs' halves: 99 %
                                  # bow more than 0.05)
  spike_bowed_side_max: 0.12      # ...or this much, if their tip is a point (spike_tip_share)
  spike_tip_arm_px: 9.0           # a spike's tip is judged with arms this long (or spike_tip_arm_ratio
  spike_tip_arm_ratio: 0.04       # of the shorter side) and five times longer:
  spike_tip_min_deg: 75.0         # with the long arms the pen turns at least this much at a tip
  spike_ruled_tip_min_deg: 60.0   # ...or this much for a tent: ruler-straight sides, or straight sides
                                  # not bulging together (spike_flat_bulge_max): a wide tent is a spike
  spike_steep_tip_deg: 100.0      # straight sides meeting at this bend or more: a spike (finger M's:
                                  # 95 % >= 101; corpus arcs with straight halves: median 87)
  spike_level_ratio: 0.85         # sides rising and falling within this ratio of the same height...
  spike_lopsided_ratio: 0.6       # ...one shorter than this share of the other: a pointy tiptoe or stomp
                                  # arc (corpus spikes: 95 % >= 0.76; finger M's differ in height)
  spike_steep_bulge_max: 0.12     # ...unless both sides bow out together more than this (a tall jump's
  spike_steep_side_bow: 0.045     # round top) and neither is straighter than this (finger M's: a side
                                  # is, or the pair bulges less, for 99 % of their steep tips)
  spike_steep_point_share: 0.7    # ...or unless its tip is this pointed (short-arm bend / long-arm bend)
  spike_tip_share_straight: 0.85  # ...or whose short-arm bend is this share of the long one (a point)
  spike_tip_share: 0.6            # bowed sides need this share: a clear point (sides at least
  spike_big_side_px: 120.0        # this long; shorter bowed sides need spike_tip_share_straight)
  spike_dome_bulge_min: 0.14      # both sides' outward bows summed: this much is a dome (an arc)...
  spike_dome_tip_share: 0.9       # ...unless its short-arm tip bend is this share of the long one
  spike_flat_bulge_max: 0.06      # sides bulging together no more than this: a spike at any tip
  hat_top_min_px: 10.0            # a hat's flat top is at least this long...
  hat_top_min_ratio: 0.2          # ...and this share of its climb's height (corpus hats >= 0.22;
                                  # arcs flattened at the apex 0.13-0.17)
  hat_side_min_deg: 55.0          # a hat's sides climb and fall at least this steeply (a square bump;
                                  # an arc with a flattened top has gentler sides)...
  hat_slant_min_deg: 35.0         # ...or, if straight (bowing at most hat_slant_bow_max), this steeply:
  hat_slant_bow_max: 0.05         # a slanted, ruled side (a stomp's gentle climb bows more)
  hat_straight_side_bow: 0.04     # sides bowing more than this must turn at the top's corners...
  hat_corner_arm_px: 30.0         # ...between arms this long...
  hat_corner_min_deg: 40.0        # ...by at least this (hats: 99 % >= 40; an arc's curved sides running
                                  # round into a flat top: median 31)
  arc_turn_min_deg: 30.0          # an arc's up-down pair turns at least this much overall            # a hat's flat top must be at least this long
  arc_flat_climb_min_deg: 12.0    # a flat (h) climb starts an arc with a flat top only if it climbs
                                  # this steeply (a low step drawn slowly; flatter, it is a line)
  tiny_segment_px: 6.0            # segments shorter than this carry no shape: joined to a neighbour

motion:
  # --- motion parsing (thesis 4.3.1, Table 4.2; SPEC section 5) ---
  tiptoe_apex_max: 0.33           # apex in the first third of a step's span: tiptoe (thesis A.3)
  stomp_apex_min: 0.67            # apex in the last third: stomp; in between: walk
  apex_band: 0.05                  # the apex's x is the middle of the points this close to the top
                                  # (a fraction of the doodle's height): a flat top has no one highest pixel
  top_band_px: 8.0                # the drawn top (a hat's bar: what a hop's feet clear, SPEC 5) is the
                                  # points this close to the highest (a bar drawn by hand wobbles 3-8 px;
                                  # bench/synthesis_check.py's `over` check: the same band)
  step_legs_angle_deg: 70.0       # max_step_length: heel distance with the legs at this angle (thesis 4.3.1)
  jump_threshold_leg_ratio: 0.75  # jump_threshold = this x leg length above the ground (thesis: "arbitrary")
  # --- motion synthesis ---
  jump_apex: feet                 # a jump's drawn arc is the path its feet clear: at the top the body's
                                  # lowest point is at the drawn apex (a child draws the arc over the
                                  # thing to jump); com: the apex is the CoM's peak (thesis A.1)
  # (which motions leave the feet apart, so that an arc after them is a leap, is the `step` tag
  # of their controller files: doodles/controllers/README.md)

app:
  # --- the window and the loop (issue 4; STYLE habit 1: fixed timestep, capped catch-up) ---
  window_width_px: 1280           # the window opens this wide (resizable; F11 toggles fullscreen)
  window_height_px: 720           # ...and this high
  update_hz: 60.0                 # the world is updated in fixed steps of 1 / this seconds
  max_catch_up_steps: 4           # after a stall at most this many steps run before the next frame
                                  # (the rest of the lag is dropped: the toy slows, it never spirals)
  fps_cap: 60.0                   # frames drawn per second at most (`play --uncapped` ignores it)
  # --- buttons and ink ---
  button_px: 88                   # side of a square icon button: at least 80 for small fingers
  button_gap_px: 8                # space between two buttons
  ink_width_px: 5                 # the stroke as drawn, before a doodle is recognised in it
  gesture_width_px: 9             # a recognised doodle's coloured ink is this wide
  marker_spacing_px: 34.0         # a doodle's shape marker (circle, triangle, ...) repeats this often
  # --- the toy's timings ---
  idle_demo_s: 45.0               # nobody touches it this long: a demo plays (the child's work waits)
  slow_motion: 0.35               # slow motion plays the character at this fraction of real speed
  trail_every_s: 0.1              # the motion trail keeps one ghost pose this often...
  trail_length: 8                 # ...and this many ghosts
  parabola_count: 6               # the fitted half-parabolae of the last this-many jumps are shown
  teleport_step_ratio: 0.75       # a stroke starting farther than this x max_step_length from the
                                  # character: it jumps to the stroke's start first (2D and 3D; no pop, issue 16)
  # --- the way there (doodles/motion/timeline.py, travel): not a move of its own, so brief
  # (owners' decision, sixth outside review F4: 974 px in 6 bounds took 4.85 s of `moves`);
  # the fewest bounds within the reach, each as quick as its flight allows ---
  travel_bound_legs: 6.0          # a bound reaches at most this many leg lengths (672 px for the
                                  # default character: the scene's width in 2 bounds; a triple
                                  # jumper's bound is about 3 body heights, 6 legs)
  travel_flight_share: 0.6        # of the joint-speed limit (40 px a frame), what a bound's CoM may
                                  # use in flight, the rest the limbs' tuck and reach: at 0.63 and
                                  # 0.66 the governor had to slow 11 and 24 of 52 bounds (130-670
                                  # px, both ways, first and later ones) by 1-6 and 1-12 %
  travel_bound_min_s: 0.4         # a short bound still takes this long: a crouch, a push, a flight
                                  # and a landing a child can see
  travel_arrive_s: 0.04           # after the last bound the crouch settles over the feet this long
                                  # (controllers/travel/arrive.yaml), then the stroke's move begins
                                  # (0.08 until the last landing ran out over 5-7 frames itself:
                                  # seventh outside review F4)
  stroke_gap_max_s: 1.5           # playing a session: the longest wait between two strokes...
  stroke_gap_default_s: 0.8       # ...and the wait when a file's strokes all start at t = 0
  undo_levels: 50                 # undo remembers this many steps (memory stays bounded)
  toast_s: 5.0                    # a message (saved, cannot open, coming soon) stays this long
  volume: 0.5                     # sound effects' volume, 0 to 1
  sample_rate_hz: 22050           # the sound effects are made with numpy at start-up at this rate
