# SPDX-License-Identifier: MIT
# The README's example: two of the paper's grains meeting head-on, then the driver's sdof model on an
# installed scene by name. Run with the package installed (pip install .) or PYTHONPATH=build/python.
import numpy as np
import pdem

# Two of the paper's steel grains meeting head-on at 1 m/s, no gravity.
system = pdem.System(walls=pdem.box_walls(0.05, 0.05, 0.05), gravity=0.0)
system.add_particles(positions=np.array([[0.025, 0.025, 0.0281], [0.025, 0.025, 0.0219]]),
                     radii=np.full(2, 0.003), masses=np.full(2, 9.08e-4),
                     velocities=np.array([[0.0, 0.0, -0.5], [0.0, 0.0, 0.5]]))
system.run(1e-7, 10000)
v = system.velocities  # (2, 3) NumPy array, in the order the grains were added
ledger = system.ledger()
print(f"restitution {v[0, 2] - v[1, 2]:.4f}, collisional loss {ledger['collision_grain']:.3g} J")

# The driver's functions return dictionaries, points also as NumPy columns.
model = pdem.model("sdof", [10.0, 15.0, 20.0], scene="paper-empty")  # an installed scene, by name
print(model["columns"]["z_amp_empty"])
