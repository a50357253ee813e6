"""Sound effects made with numpy at start-up (no asset files); silence without a device.

spring: a rising, wobbling "boing" (jumps, hops, leaps); whoosh: noise swept up and down
through a resonant filter (flips); tap: a short knock (steps); swish: a soft high noise
that fades (slides and shuffles). Every sound is a float array in [-1, 1] first, so the
shapes are testable without any audio device.
"""

from __future__ import annotations

import numpy as np
import pygame

from doodles.motion.synth.registry import Registry, default_registry

# which sound a motion makes is its controller file's `sound:` (registry SOUNDS names them)


def _envelope(n: int, attack: float, rate: int) -> np.ndarray:
    t = np.arange(n) / rate
    env = np.minimum(1.0, t / max(attack, 1e-4))
    return env * np.exp(-3.0 * t / (n / rate))


def spring(rate: int) -> np.ndarray:
    t = np.arange(int(0.45 * rate)) / rate
    freq = 180.0 + 520.0 * t / t[-1] + 40.0 * np.sin(2 * np.pi * 14.0 * t)
    phase = 2 * np.pi * np.cumsum(freq) / rate
    return 0.8 * np.sin(phase) * _envelope(len(t), 0.005, rate)


def whoosh(rate: int, seed: int = 7) -> np.ndarray:
    n = int(0.6 * rate)
    noise = np.random.default_rng(seed).uniform(-1.0, 1.0, n)
    t = np.arange(n) / rate
    centre = 300.0 + 1500.0 * np.sin(np.pi * t / t[-1])  # a sweep up and back down
    out, low, band = np.zeros(n), 0.0, 0.0
    q = 0.25
    f = 2.0 * np.sin(np.pi * centre / rate)  # state-variable filter
    for i in range(n):
        low += f[i] * band
        high = noise[i] - low - q * band
        band += f[i] * high
        out[i] = band
    out *= np.sin(np.pi * t / t[-1]) ** 2
    return 0.9 * out / max(1e-9, float(np.max(np.abs(out))))


def tap(rate: int, seed: int = 3) -> np.ndarray:
    n = int(0.09 * rate)
    t = np.arange(n) / rate
    body = np.sin(2 * np.pi * 150.0 * t) * np.exp(-t / 0.018)
    click = np.random.default_rng(seed).uniform(-1, 1, n) * np.exp(-t / 0.004)
    return 0.9 * (0.8 * body + 0.35 * click)


def swish(rate: int, seed: int = 5) -> np.ndarray:
    n = int(0.4 * rate)
    noise = np.random.default_rng(seed).uniform(-1.0, 1.0, n)
    high = np.diff(noise, prepend=0.0) * 0.5  # a first difference: a hiss
    t = np.arange(n) / rate
    return 0.6 * high * np.sin(np.pi * t / t[-1]) * np.exp(-2.0 * t)


SYNTHS = {"spring": spring, "whoosh": whoosh, "tap": tap, "swish": swish}


class Sounds:
    """The effects, ready to play; silent (and never failing) without an audio device."""

    def __init__(self, rate: int, volume: float, enabled: bool = True,
                 registry: Registry | None = None) -> None:
        self.sounds: dict[str, pygame.mixer.Sound] = {}
        self.muted = False
        # read at start-up, so a broken controller file is met before the first stroke
        self.registry = registry or default_registry()
        if enabled:
            self._load(rate, volume)

    @property
    def available(self) -> bool:
        return bool(self.sounds)

    def _load(self, rate: int, volume: float) -> None:
        try:
            if not pygame.mixer.get_init():
                pygame.mixer.init(frequency=rate, size=-16, channels=2, buffer=512)
            got = pygame.mixer.get_init()
            if got is None:
                raise pygame.error("no mixer")
            got_rate, _, channels = got
            for name, synth in SYNTHS.items():
                wave = np.clip(synth(got_rate) * volume, -1.0, 1.0)
                pcm = (wave * 32767).astype(np.int16)
                if channels > 1:
                    pcm = np.repeat(pcm[:, None], channels, axis=1)
                self.sounds[name] = pygame.sndarray.make_sound(np.ascontiguousarray(pcm))
        except (pygame.error, ValueError, TypeError):
            self.sounds = {}  # no device, or one we cannot feed: silence

    def play(self, name: str) -> None:
        if self.muted or name not in self.sounds:
            return
        try:
            self.sounds[name].play()
        except pygame.error:
            pass

    def for_motion(self, kind: str) -> None:
        self.play(self.registry.sound_of(kind))

    def close(self) -> None:
        self.sounds = {}
        if pygame.mixer.get_init():
            pygame.mixer.quit()
