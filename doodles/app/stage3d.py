"""The 3D stage (issue 6 item 3; SPEC section 7): the same doodles, a character on a 3D ground.

It stands in for Stage (doodles/app/stage.py) when the 3D button is on, with the same
methods the drawing screen uses. Strokes are still drawn in scene pixels on the screen;
at pen-up each stroke is mapped into its vertical planes Q through the camera of the
moment and planned as motions on the ground (doodles/world/plan3d.py), continuing from
where the character will stand then; the Performer3D (doodles/app/performer3d.py) plays
the plans one after another, making the poses as they are shown.

Live, as in 2D (issue 17): while the pen moves, the screen's gestures come out of the
incremental analyser as soon as it is certain of them; each is coloured at once (its
colour and marker, painted onto the frame's cached background), and the part of the
stroke they cover is planned (plan_stroke, done=False: only the motions already certain),
the new motions handed to the performer as a plan of their own, so the character starts
each move before pen-up. Pen-up plans the whole stroke (the record undo, replay and the
session keep) and hands over the motions not yet sent.

A finished stroke is kept as its 3D path in the world (metres), so orbiting the camera
(arrow keys, the orbit button: round the doodles, Stage3D.orbit) shows the doodle and
the character from the new side.
The motion trail (ghosts of the last poses) and the jumps' planned centre-of-mass paths
(the parabolae) are drawn in the world too. A session is saved with mode 3d and the
camera its strokes were drawn under (Stage3D.session_camera), so it replays the same
moves; a stroke drawn after orbiting is saved as its 3D path seen through that camera
(the same ground points). The camera follows the character when it would leave
the screen (Stage3D.follow), the same way: a new camera, the strokes seen through it.
The 3D ground is flat and bare: a level's props, boxes and goal are 2D only (the sky
colour is kept).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pygame

from doodles.character.model import Character
from doodles.config import Config
from doodles.io.character import read_character as load_character
from doodles.io.session import Session
from doodles.motion.parse import ParseState
from doodles.render import draw3d
from doodles.services.scene import scene_for
from doodles.sketch.analyzer import Analyzer
from doodles.world.camera import Camera, camera_usable
from doodles.world.map3d import PX_PER_M
from doodles.world.plan3d import Plan3D, plan_stroke, unrolled_scene

from . import palette
from .canvas import InkLayer, View, draw_marker, marker_indices
from .drawing3d import Drawing3D, Seen, Stroke3D
from .performer3d import Performer3D
from .stage import SessionClock, draw_pencil

FPS = 60.0
ORBIT_KEY_DEG = 10.0     # one arrow key press left / right
PITCH_KEY_DEG = 5.0      # one arrow key press up / down
ORBIT_BUTTON_DEG = 30.0  # one press of the orbit button
# The camera follows (issue 17): the character is kept inside this part of the scene
# (fractions of its width and height: the top margin leaves the toolbar's row clear);
# when it leaves it, the camera pans until it is well inside (BRING_TO), and then rests:
# a pan is a short glide now and then, not a redraw of the ground every frame.
KEEP_IN = (0.06, 0.17, 0.94, 0.97)
BRING_TO = (0.3, 0.22, 0.7, 0.92)
FOLLOW_RATE = 12.0       # the pan closes this fraction of the gap per second...
FOLLOW_EVERY = 2         # ...moving the camera every this many updates (30 a second: each
                         # move redraws the ground and every doodle on it)


class Stage3D(SessionClock):
    """One 3D session being drawn and performed (the Stage interface, in 3D)."""

    mode = "3d"

    def __init__(self, config: Config, window_size: tuple[int, int], level: str = "default",
                 character: str = "default", camera: Camera | None = None) -> None:
        self.config, self.level, self.character_name = config, level, character
        self.scene = scene_for(level, character, config)
        self.character: Character = load_character(character)
        self.ghost = draw3d.ghost_of(self.character, palette.GHOST, palette.GHOST_FAR)
        self.camera = camera or Camera(width=self.scene.width, height=self.scene.height)
        self.drawing = Drawing3D(config.app.undo_levels)
        self.origin: float | None = None
        self.started: list[str] = []
        self.finished: list[Stroke3D] = []
        self.pen: tuple[float, float] | None = None
        self.live_gestures: list = []     # the stroke being drawn: its gestures so far,
        self._start: tuple[np.ndarray | None, float | None, Camera] = (None, None, self.camera)
        # (where and how it starts: after, heading, camera)
        self._sent = 0                    # and how many of its motions were performed
        self._strokes_begun = 0           # the stroke drawn now: its pieces share this key
        self.parse_state = ParseState(unrolled_scene(self.scene), config.motion)
        right = self.camera.basis()[0]      # standing below the camera's target, facing right
        target = self.camera.target
        self.performer = Performer3D(self.character, config.app, (target[0], 0.0, target[2]),
                                     math.atan2(right[2], right[0]))
        self.panning = False
        self._follow_tick = 0
        self.resize(window_size)

    # --- the picture ----------------------------------------------------------------------
    def resize(self, window_size: tuple[int, int]) -> None:
        self.view = View((self.scene.width, self.scene.height), window_size)
        self._world: tuple[int, pygame.Surface] | None = None
        self._ground: tuple[tuple, pygame.Surface] | None = None
        self._background: tuple[tuple, pygame.Surface, list[int]] | None = None
        self._flight_px: dict[int, tuple[np.ndarray, tuple, draw3d.ScreenPath]] = {}
        self._live_ink: tuple[pygame.Surface, InkLayer, list[int]] | None = None

    def orbit(self, yaw_deg: float = 0.0, pitch_deg: float = 0.0) -> None:
        """Walk round the doodles: the yaw turns about the middle of their ground (where
        the character performs), a point that stays put while nothing new is drawn, so
        orbiting back returns to the same view and the doodles stay on the screen; with
        none yet, about the character. The pitch tilts about the camera's target. A turn
        that would leave no usable camera (out of the world's range) is not taken."""
        turned = draw3d.orbit(self.camera, yaw_deg, pitch_deg, pivot=self.orbit_pivot())
        if camera_usable(turned):
            self.camera = turned

    def orbit_pivot(self) -> tuple[float, float, float]:
        paths = [s.path for s in self.drawing.strokes if len(s.path)]
        if not paths:
            x, y, z = (float(v) for v in self.performer.frame.joints["pelvis"])
            return (x, y, z)
        ground = np.concatenate(paths)[:, [0, 2]]
        x, z = (ground.min(axis=0) + ground.max(axis=0)) / 2.0
        return (float(x), 0.0, float(z))

    # --- the pen --------------------------------------------------------------------------
    def pen_down(self, x: float, y: float, t: float) -> None:
        if self.drawing.live is not None:
            self._end_stroke()
        self.drawing.live = [(x, y, t)]
        self.live_gestures = []
        self._live_ink = None
        first = not self.drawing.strokes and not self.performer.busy
        self._start = (None if first else self.performer.final_point,
                       self.performer.final_heading, self.camera)
        self._sent = 0                                 # motions handed to the performer
        self._strokes_begun += 1
        self.analyzer = Analyzer(self.config.sketch)   # the screen's gestures, found as the
        self.analyzer.add(x, y, t)                     # pen moves (pen-up only finishes)

    def pen_move(self, x: float, y: float, t: float) -> None:
        live = self.drawing.live
        if live is None:
            return
        live.append((x, y, max(t, live[-1][2])))
        found = self.analyzer.add(*live[-1])
        if found:
            self.live_gestures += found
            self._perform_live()

    def pen_up(self, x: float, y: float, t: float) -> None:
        live = self.drawing.live
        if live is None:
            return
        if (x, y) != live[-1][:2]:
            self.pen_move(x, y, t)
        self._end_stroke()

    @property
    def drawing_now(self) -> bool:
        return self.drawing.live is not None

    def _perform_live(self) -> None:
        """The stroke so far, up to its last certain gesture, planned on the ground: the
        motions certain now and not yet sent go to the performer (a plan of their own)."""
        gestures, live = self.live_gestures, self.drawing.live
        assert live is not None, "only while a stroke is drawn"
        points = tuple(live[: gestures[-1].end + 1])
        if len(points) < 2:
            return
        after, heading, camera = self._start
        plan = plan_stroke(points, self.scene, camera, self.config, after, heading,
                           dataclasses.replace(self.parse_state), list(gestures), done=False)
        self._send(plan)

    def _send(self, plan: Plan3D) -> None:
        """The plan's motions from the first not yet sent on, to the performer."""
        if len(plan.motions) <= self._sent:
            return
        k = self._sent
        self.performer.add(Plan3D(plan.mapped, plan.motions[k:], plan.placements[k:],
                                  plan.teleport and k == 0, plan.end_heading),
                           stroke=self._strokes_begun)     # one stroke: one recovery
        self._sent = len(plan.motions)

    def _end_stroke(self) -> None:
        points = tuple(self.drawing.live or ())
        self.drawing.live = None
        self._live_ink = None
        if len(points) < 2:
            return
        after, heading, camera = self._start
        self.live_gestures += self.analyzer.finish()
        stroke = self._plan(points, camera, after, heading, self.analyzer.gestures)
        self.drawing.change(self.drawing.strokes + [stroke])
        self._send(stroke.plan)           # what pen-up made certain (all of it in one go
        self.finished.append(stroke)      # if nothing was certain before)

    def _plan(self, points, camera: Camera, after, heading: float | None,
              gestures=None) -> Stroke3D:
        plan = plan_stroke(points, self.scene, camera, self.config, after, heading,
                           self.parse_state, gestures)
        return Stroke3D(points, camera, plan.mapped.world_path(), plan)

    # --- whole-drawing actions ------------------------------------------------------------
    def _rest_after(self) -> None:
        """Undone, redone or cleared: the character stands where the strokes left it."""
        strokes = self.drawing.strokes
        if strokes:
            plan = strokes[-1].plan
            self.performer.rest_at(plan.end_point, plan.end_heading)
        else:
            self.performer.restart()
        self.origin = None
        self._background = None

    def undo(self) -> bool:
        if not self.drawing.undo():
            return False
        self._rest_after()
        return True

    def redo(self) -> bool:
        if not self.drawing.redo():
            return False
        self._rest_after()
        return True

    def clear(self) -> bool:
        """One undo step, as in 2D: undo brings the page back."""
        if not self.drawing.strokes:
            return False
        self.drawing.change([])
        self._rest_after()
        return True

    def load_camera(self, session: Session) -> Camera:
        return Camera.from_json(session.camera, self.scene.width, self.scene.height)

    def load(self, session: Session) -> None:
        """Open a 3D session: its camera, its strokes mapped through it, the moves replayed."""
        self.camera = self.load_camera(session)
        self._plan_all(session.strokes)
        self.origin = None
        self._background = None
        self.replay()

    def adopt(self, strokes, replay: bool = True, camera: Camera | None = None,
              view: Camera | None = None) -> None:
        """Take over a page's strokes (Stage.adopt): drawn on the screen under `camera`
        (a 2D page: this stage's own), then seen through `view` (the camera turned as it
        was); undo takes them back one by one."""
        if camera is not None:
            self.camera = camera
        self._plan_all(strokes)
        self._rest_after()
        if view is not None:
            self.camera = view
        if replay:
            self.replay()

    def _plan_all(self, strokes) -> None:
        """Plan every stroke under the camera; undo takes them back one by one."""
        self.parse_state = ParseState(unrolled_scene(self.scene), self.config.motion)
        planned, after, heading = [], None, None
        for points in strokes:
            if len(points) < 2:
                continue
            stroke = self._plan(tuple(tuple(map(float, p)) for p in points), self.camera,
                                after, heading)
            planned.append(stroke)
            after, heading = stroke.plan.end_point, stroke.plan.end_heading
        self.drawing = Drawing3D(self.config.app.undo_levels)
        self.drawing.adopt(planned)

    def replay(self) -> None:
        self.performer.restart([s.plan for s in self.drawing.strokes])

    @property
    def session_camera(self) -> Camera:
        """The camera a session is saved with: the one its first stroke was drawn under
        (else the current one). Strokes are saved as drawn under it, so an opened session
        makes the same moves: recognition depends on the view (an arc seen from the side
        may look like a spike), so re-projecting strokes through an orbited camera would
        change them."""
        return self.drawing.strokes[0].camera if self.drawing.strokes else self.camera

    def records(self) -> tuple:
        """The strokes as the session camera sees them (anything with `.points`): a stroke
        drawn under it is itself; one drawn under another is its 3D path projected through
        it (the same ground points, the same planes Q; its moves may differ on opening)."""
        out: list[Stroke3D | Seen] = []
        camera = self.session_camera
        for s in self.drawing.strokes:
            if s.camera == camera:
                out.append(s)
                continue
            xy = draw3d.project_many(camera, s.path)
            out.append(Seen(tuple((float(x), float(y), float(p[2]))
                                  for (x, y, _), p in zip(xy, s.points, strict=True))))
        return tuple(out)

    def session(self) -> Session:
        return Session(level=self.level, character=self.character_name, mode="3d",
                       strokes=tuple(tuple(r.points) for r in self.records()),
                       camera=self.session_camera.to_json())

    # --- stepping and drawing -------------------------------------------------------------
    def update(self, dt: float, speed: float = 1.0) -> None:
        self.started += self.performer.update(dt * speed)
        if self.drawing.live is None:    # never under a pen: the stroke is drawn on screen
            self.follow(dt)

    def follow(self, dt: float) -> None:
        """Keep the character on the screen: when any of its joints is outside KEEP_IN,
        the camera slides along the ground (eye and target together, the view's angle
        kept) to bring it back, sideways for the sides and backwards for the top and
        the bottom (a character too near, or jumping out of the top, gets smaller). The
        doodles it performs are where it is, so they come along."""
        camera = self.camera
        joints = np.array(list(self.performer.frame.joints.values()), dtype=float)
        seen = draw3d.project_many(camera, joints)
        if (seen[:, 2] <= 0.05).any():
            over_x, over_y = 0.0, camera.height * 0.25   # behind the eye: step back
            self.panning = True
        else:
            lo, hi = seen[:, :2].min(axis=0), seen[:, :2].max(axis=0)
            if not self.panning:
                self.panning = _outside(lo, hi, KEEP_IN, camera) != (0.0, 0.0)
            if not self.panning:
                return
            over_x, over_y = _outside(lo, hi, BRING_TO, camera)
        if abs(over_x) < 1.0 and over_y < 1.0:
            self.panning = False
            return
        self._follow_tick += 1
        if self._follow_tick % FOLLOW_EVERY:
            return
        dt *= FOLLOW_EVERY
        _, _, forward = camera.basis()
        depth = float(np.median(seen[:, 2])) if (seen[:, 2] > 0.05).all() else 1.0
        metres = depth / camera.focal_px                # one pixel at the character
        side = np.array(camera.basis()[0], dtype=float)
        side[1] = 0.0
        back = -np.array(forward, dtype=float)
        back[1] = 0.0
        side /= max(float(np.linalg.norm(side)), 1e-9)
        back /= max(float(np.linalg.norm(back)), 1e-9)
        gain = min(1.0, FOLLOW_RATE * dt)
        shift = (side * over_x + back * over_y * 1.5) * metres * gain
        ex, ey, ez = (float(v) for v in np.add(camera.eye, shift))
        tx, ty, tz = (float(v) for v in np.add(camera.target, shift))
        moved = dataclasses.replace(camera, eye=(ex, ey, ez), target=(tx, ty, tz))
        if not camera_usable(moved):
            # a camera looking (nearly) straight up sees the character out of the top
            # however far it slides: it would slide out of the world (issue 13's range)
            # until eye and target are one point; stay where it is instead
            self.panning = False
            return
        self.camera = moved

    def hint_anchor(self) -> tuple[float, float, float]:
        """Where the hint's arc starts (window px: the character's feet as the camera sees
        them) and how long it is on the screen (one step of this character, to the right)."""
        joints = self.performer.frame.joints
        feet = (np.array(joints["ankle_l"], dtype=float) + joints["ankle_r"]) / 2.0
        feet[1] = 0.0
        right = np.array(self.camera.basis()[0], dtype=float)
        right[1] = 0.0
        right /= max(float(np.linalg.norm(right)), 1e-9)
        ahead = feet + right * (0.8 * self.scene.max_step_length / PX_PER_M)
        x0, y0, _ = self.camera.project(feet.tolist())
        x1, _, _ = self.camera.project(ahead.tolist())
        px, py = self.view.px(x0, y0)
        return float(px), float(py), float(x1 - x0) * self.view.scale

    def _world_surface(self, target: pygame.Surface) -> pygame.Surface:
        if self._world is None or self._world[0] != id(target):
            self._world = (id(target), target.subsurface(self.view.rect))
        return self._world[1]

    def _background_for(self, size: tuple[int, int]) -> pygame.Surface:
        """Ground, grid and the finished doodles' 3D paths, cached per camera; a new
        stroke is painted onto it, the rest only on a new camera, undo, redo or clear
        (from the cached ground and grid, drawn again only for a new camera)."""
        strokes = self.drawing.strokes
        cached = self._background
        key = (self.camera, size, self.panning)   # a glide's frames: no markers (cheaper)
        if cached is None or cached[0] != key:
            cached = self._background = (key, self._ground_for(size).copy(), [])
        painted = cached[2]
        if painted != [id(s) for s in strokes[: len(painted)]]:
            self._background = None
            return self._background_for(size)
        for s in strokes[len(painted):]:
            self._paint_path(cached[1], s, markers=not self.panning)
            painted.append(id(s))
        return cached[1]

    def _paint_path(self, surface: pygame.Surface, stroke: Stroke3D,
                    markers: bool = True) -> None:
        """A finished stroke's 3D path, each doodle in its colour and marker as it was
        while drawn (the pen's ink between them): one projection, a polyline a doodle.
        While the camera glides the markers wait (they come back when it rests)."""
        scale = self.view.scale
        seen = draw3d.screen_path(self.camera, stroke.path, scale, 3)
        if seen.polyline is None or len(seen.polyline) != len(stroke.path):
            seen.draw(surface, palette.PEN)          # partly behind the eye: plain ink
            return
        seen.draw(surface, palette.PEN)
        params = self.config.app
        width = max(3, int(round(params.gesture_width_px * 0.7 * scale)))
        size = max(2, int(round(params.gesture_width_px * 0.8 * scale)))
        for gesture in stroke.plan.mapped.gestures[0]:
            part = seen.polyline[max(0, gesture.start): gesture.end + 1]
            if len(part) < 2:
                continue
            style = palette.style_for(gesture.kind)   # its colour and its shape, as in 2D
            pygame.draw.lines(surface, style.colour, False, part, width)
            if not markers:
                continue
            for i in marker_indices(np.asarray(part), params.marker_spacing_px * scale):
                draw_marker(surface, style.marker, (int(part[i][0]), int(part[i][1])), size,
                            style.colour)

    def _live_background(self, background: pygame.Surface) -> pygame.Surface:
        """The background with the stroke being drawn on it, as in 2D: plain ink, each
        gesture in its colour and marker as soon as it is found; painted a new piece a
        frame onto a copy made at pen-down (or when the camera turns)."""
        cached = self._live_ink
        if cached is None or cached[0] is not background:
            view = View((self.scene.width, self.scene.height), background.get_size())
            cached = self._live_ink = (background, InkLayer.over(background.copy(), view,
                                                                 self.config.app), [0, 0])
        _, ink, done = cached
        live, gestures = self.drawing.live, self.live_gestures
        assert live is not None, "only while a stroke is drawn"
        if done[0] == 0 and live:
            ink.add_dot(live[0])
            done[0] = 1
        for k in range(done[0], len(live)):
            ink.add_segment(live[k - 1], live[k])
        done[0] = len(live)
        if len(gestures) > done[1]:
            points = np.asarray(live, dtype=float)
            for gesture in gestures[done[1]:]:
                ink.paint_gesture(points, gesture)
            done[1] = len(gestures)
        return ink.surface

    def _ground_for(self, size: tuple[int, int]) -> pygame.Surface:
        key = (self.camera, size, self.view.scale)
        if self._ground is None or self._ground[0] != key:
            surface = pygame.Surface(size)
            draw3d.draw_ground(surface, self.camera, self.view.scale, sky=self.scene.sky)
            self._ground = (key, surface)
        return self._ground[1]

    def _flight_path(self, path: np.ndarray) -> draw3d.ScreenPath:
        """A jump's planned path as the camera sees it (made once per path and camera)."""
        key = (self.camera, self.view.scale)
        cached = self._flight_px.get(id(path))
        if cached is not None and cached[0] is path and cached[1] == key:
            return cached[2]
        if len(self._flight_px) > 4 * self.config.app.parabola_count:
            self._flight_px.clear()
        screen = draw3d.screen_path(self.camera, path, self.view.scale, 3, dashed=True)
        self._flight_px[id(path)] = (path, key, screen)
        return screen

    def draw(self, target: pygame.Surface, parabolae: bool = False, trail: bool = False) -> None:
        world = self._world_surface(target)
        if self.view.rect.size != target.get_size():
            target.fill(self.scene.sky)
        background = self._background_for(world.get_size())
        if self.drawing.live is not None:
            background = self._live_background(background)
        world.blit(background, (0, 0))
        scale = self.view.scale
        if parabolae:
            for path in self.performer.flights:
                self._flight_path(path).draw(world, palette.PARABOLA)
        if trail:
            for joints in self.performer.trail:
                draw3d.draw_character_3d(world, self.camera, joints, self.ghost, scale,
                                         shadow=False)
        draw3d.draw_character_3d(world, self.camera, self.performer.frame.joints,
                                 self.character, scale)
        if self.pen is not None:
            draw_pencil(target, self.view.px(*self.pen))


def _outside(lo, hi, box, camera: Camera) -> tuple[float, float]:
    """How far (px) the extent lo..hi sticks out of box (fractions of the scene): x
    signed (negative: out on the left), y as one amount (either edge: step back)."""
    left, top, right, bottom = (box[0] * camera.width, box[1] * camera.height,
                                box[2] * camera.width, box[3] * camera.height)
    over_x = min(0.0, lo[0] - left) + max(0.0, hi[0] - right)
    over_y = max(0.0, top - lo[1]) + max(0.0, hi[1] - bottom)
    return float(over_x), float(over_y)
