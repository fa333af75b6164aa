"""The VFO tracker (Section 3.2, eqs. 24-26) written in Python: trackers/vfo/vfo.cpp's law, line
for line, with ntrailer.math so that it runs on floats and on Jets (the exact β̇ works with it).

    Φ_ω = k_a e_a + θ̇_a,   Φ_v = h_x cos θ_N + h_y sin θ_N                        (24)
    h = k_p [e_x, e_y] + [ẋ_t, ẏ_t],   e_a = θ_a − θ_N                             (25)
    θ_a = Atan2c(σ h_y, σ h_x),   θ̇_a = (ḣ_y h_x − h_y ḣ_x)/(h_x² + h_y²)         (26)
"""

import ntrailer
from ntrailer.math import sin_cos, value


class PyVfo(ntrailer.Tracker):
    def __init__(self, k_a=2.0, k_p=1.0):
        super().__init__()
        self.k_a, self.k_p = k_a, k_p

    def memory_size(self):
        return 1  # the Atan2c of θ_a

    def signal_names(self):
        return ["theta_a", "e_a"]  # θ_a (26) and e_a = θ_a − θ_N: columns tracker.theta_a, tracker.e_a

    def law(self, inp, ctx):
        r, q, kp = inp.ref, inp.q, self.k_p
        th = q.theta
        s, c = sin_cos(th)
        hx = kp * (r.q.x - q.x) + r.dq.x  # (25)
        hy = kp * (r.q.y - q.y) + r.dq.y
        v = hx * c + hy * s               # (24) pushing control
        dhx = kp * (r.dq.x - v * c) + r.ddq.x
        dhy = kp * (r.dq.y - v * s) + r.ddq.y
        theta_a = ctx.atan2c(0, inp.sigma * hy, inp.sigma * hx, value(th))  # (26)
        dtheta_a = (dhy * hx - hy * dhx) / (hx * hx + hy * hy)
        if ctx.logging():
            ctx.signal(0, theta_a)
            ctx.signal(1, theta_a - th)
        return self.k_a * (theta_a - th) + dtheta_a, v  # (24) orienting control
