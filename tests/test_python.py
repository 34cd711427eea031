# SPDX-License-Identifier: MIT
"""`import pdem` (python): the System's arrays and physics, its
refusals, and the driver's functions against the exact models.

Run by ctest with the built module on PYTHONPATH; argument: the scenes folder.
"""
import json
import math
import os
import sys
import tempfile
import unittest

import numpy as np

import pdem

SCENES = sys.argv.pop(1) if len(sys.argv) > 1 else "scenes"


def head_on(gamma_n, gamma_t=0.0):
    """Two grains 0.2 mm apart closing at 1 m/s along z, inside a 5 cm box without gravity."""
    system = pdem.System(walls=pdem.box_walls(0.05, 0.05, 0.05), gravity=0.0,
                         contact={"gamma_n": gamma_n, "gamma_t": gamma_t})
    system.add_particles(np.array([[0.025, 0.025, 0.0281], [0.025, 0.025, 0.0219]]), np.full(2, 0.003),
                         np.full(2, 9.08e-4), velocities=np.array([[0, 0, -0.5], [0, 0, 0.5]]))
    system.reset_ledger()
    return system


class SystemPhysics(unittest.TestCase):
    def test_an_elastic_collision_rebounds_at_its_approach_speed(self):
        s = head_on(0.0)
        s.run(1e-7, 10000)
        v = s.velocities
        self.assertAlmostEqual(v[0, 2] - v[1, 2], 1.0, delta=1e-6)
        self.assertLess(abs(s.ledger()["residual"]), 1e-9)

    def test_a_damped_collision_loses_what_the_collisional_account_holds(self):
        s = head_on(3660.0)
        kinetic_in = 0.5 * 9.08e-4 * 0.25 * 2
        s.run(1e-7, 10000)
        ledger = s.ledger()
        rebound = s.velocities[0, 2] - s.velocities[1, 2]
        self.assertTrue(0.5 < rebound < 1.0, rebound)
        lost = kinetic_in - ledger["kinetic_translational"]
        self.assertAlmostEqual(lost, ledger["collision_grain"], delta=1e-4 * lost)

    def test_contact_forces_add_up_to_the_grains_forces(self):
        # 64 grains on a lattice closer than their diameter: every neighbour touches.
        s = pdem.System(walls=pdem.box_walls(0.05, 0.05, 0.05), gravity=0.0)
        g = np.arange(4) * 0.00598 + 0.01
        x = np.array([[a, b, c] for a in g for b in g for c in g])
        rng = np.random.default_rng(3)
        s.add_particles(x, np.full(len(x), 0.003), np.full(len(x), 9.08e-4),
                        velocities=rng.normal(0, 0.1, x.shape), angular_velocities=rng.normal(0, 50, x.shape))
        c = s.contacts()
        self.assertGreater(len(c["particle"]), 100)
        total = np.zeros_like(x)
        pair = c["normal_force"][:, None] * c["normal"] + c["tangential_force"]
        np.add.at(total, c["particle"], pair)
        grains = c["other"] >= 0
        np.add.at(total, c["other"][grains], -pair[grains])
        f = s.forces()
        self.assertLess(np.abs(total - f).max(), 1e-12 * np.abs(f).max())
        rates = s.dissipation_rates()
        for account, power, which in (("collision_grain", "collision_power", grains),
                                      ("friction_grain", "friction_power", grains),
                                      ("collision_wall", "collision_power", ~grains),
                                      ("friction_wall", "friction_power", ~grains)):
            self.assertAlmostEqual(rates[account].sum(), c[power][which].sum(),
                                   delta=1e-12 * abs(c[power]).sum() + 1e-300, msg=account)
        self.assertGreater(c["friction_power"][grains].sum(), 0.0)
        self.assertGreaterEqual(c["friction_power"].min(), 0.0)

    def test_setting_positions_within_the_skin_keeps_the_neighbour_list(self):
        s = head_on(3660.0)
        s.evaluate_forces()
        builds = s.neighbor_list_builds
        x = s.positions
        x[:, 0] += 1e-5
        x[0, 1] += 2e-5
        s.positions = x
        s.evaluate_forces()
        self.assertEqual(s.neighbor_list_builds, builds)
        np.testing.assert_array_equal(s.positions, x)
        x[0, 1] += 0.002  # beyond the skin
        s.positions = x
        s.evaluate_forces()
        self.assertEqual(s.neighbor_list_builds, builds + 1)


class SystemRefusals(unittest.TestCase):
    def test_bad_input_raises_and_changes_nothing(self):
        s = head_on(3660.0)
        before = s.positions
        with self.assertRaisesRegex(ValueError, r"positions must have shape \(2, 3\) \(got \(3, 3\)\)"):
            s.positions = np.zeros((3, 3))
        bad = before.copy()
        bad[1, 2] = -1.0
        with self.assertRaisesRegex(ValueError, "set_positions: grain 1"):
            s.positions = bad
        np.testing.assert_array_equal(s.positions, before)
        with self.assertRaisesRegex(ValueError, "time step dt must be finite"):
            s.run(1.0, 1)
        with self.assertRaisesRegex(ValueError, r"positions must be an \(N, 3\) array \(got 1 dimensions\)"):
            s.add_particles(np.array([0.01, 0.01, 0.01]), np.full(1, 0.003), np.full(1, 1e-3))
        with self.assertRaisesRegex(ValueError, "a wall needs its normal and a point"):
            pdem.System(walls=[{"normal": (0, 0, 1)}])
        with self.assertRaisesRegex(TypeError, "unexpected setting 'gravty'"):
            pdem.System(gravty=1.0)
        with self.assertRaisesRegex(ValueError, r"contact.mu must be finite and in \[0, inf\)"):
            pdem.System(contact={"mu": -1.0})

    def test_a_setting_of_the_wrong_type_raises_type_error_naming_it(self):
        # They raised a bare RuntimeError ("Unable to cast ..."), and ledger=2 passed as True.
        cases = [(dict(gravity="9.81"), "gravity must be a number"),
                 (dict(ledger=2), "ledger must be True or False"),
                 (dict(threads=2.5), "threads must be an integer"),
                 (dict(walls=[{"normal": "abc", "point": [0, 0, 0]}]), "a wall's normal must be 3 numbers"),
                 (dict(periodic={"x": (0,)}), r"periodic\['x'\] must be a pair")]
        for settings, words in cases:
            with self.assertRaisesRegex(TypeError, words):
                pdem.System(**settings)
        pdem.System(ledger=np.bool_(True), gravity=np.float64(9.81))  # NumPy's scalars are numbers and flags

    def test_an_unstable_step_raises_and_the_system_stays_stopped(self):
        s = pdem.System(walls=pdem.box_walls(0.05, 0.05, 0.05), gravity=0.0)
        s.add_particles(np.array([[0.02, 0.025, 0.025], [0.0262, 0.025, 0.025]]), np.full(2, 0.003),
                        np.full(2, 9.08e-4), velocities=np.array([[80.0, 0, 0], [-80.0, 0, 0]]))
        dt = s.max_time_step()
        with self.assertRaisesRegex(pdem.UnstableError, "overlap of grain"):
            s.run(dt, 2000)
        with self.assertRaises(pdem.UnstableError):
            s.run(dt, 1)


class ComplexInput(unittest.TestCase):
    def test_complex_arrays_are_refused_not_cast(self):
        # NumPy's cast dropped the imaginary part with only a ComplexWarning.
        s = head_on(0.0)
        before = s.positions
        with self.assertRaisesRegex(TypeError, "not complex ones"):
            s.positions = before + 1e-9j
        np.testing.assert_array_equal(s.positions, before)
        with self.assertRaisesRegex(TypeError, "not complex ones"):
            s.add_particles([[0.01, 0.01, 0.01 + 0j]], [0.003], [9.08e-4])
        self.assertEqual(len(s.positions), 2)


class DriverFunctions(unittest.TestCase):
    empty = SCENES + "/paper-empty.toml"

    def test_sdof_is_the_exact_oscillator(self):
        r = pdem.model("sdof", [10.0, 15.0, 20.0], scene=self.empty)
        enclosure = r["meta"]["scene_resolved"]["enclosure"]
        m, k, c = enclosure["mass"], enclosure["spring"], enclosure["dashpot"]
        self.assertAlmostEqual(r["natural_frequency_empty"], math.sqrt(k / m) / (2 * math.pi), places=12)
        for f, ratio in zip(r["columns"]["f"], r["columns"]["ratio_empty"]):
            w = 2 * math.pi * f  # base excitation: |X / Y| = |k + i w c| / |k - m w^2 + i w c|
            self.assertAlmostEqual(ratio, abs(complex(k, w * c)) / abs(complex(k - m * w * w, w * c)), places=10)

    def test_run_and_sweep_of_the_empty_enclosure_follow_the_oscillator(self):
        exact = pdem.model("sdof", [14.0, 15.0], scene=self.empty)["columns"]["z_amp_empty"]
        point = pdem.run(scene=self.empty, frequency=15.0)["point"]
        self.assertAlmostEqual(point["z_amp"], exact[1], delta=1e-3 * exact[1])
        sweep = pdem.sweep(scene=self.empty, frequencies=[14.0, 15.0], threads=2)
        np.testing.assert_allclose(sweep["columns"]["f"], [14.0, 15.0])
        np.testing.assert_allclose(sweep["columns"]["z_amp"], exact, rtol=1e-3)
        self.assertEqual(len(sweep["points"]), 2)

    def test_the_zero_restitution_model_closes_its_energy_balance(self):
        r = pdem.model("zero-restitution", [15.0], clearance=0.03, cycles=200)
        p = r["points"][0]
        self.assertEqual(r["meta"]["clearance"], 0.03)
        self.assertLess(abs(p["energy_residual"]), 1e-9 * p["W_base"])
        self.assertGreater(p["E_imp"], 0.0)

    def test_bad_driver_input_raises(self):
        with self.assertRaisesRegex(ValueError, "frequency must be in"):
            pdem.run(scene=self.empty, frequency=-1.0)
        with self.assertRaisesRegex(ValueError, "model must be 'sdof' or 'zero-restitution'"):
            pdem.model("sdf", [15.0])
        with self.assertRaises(ValueError):
            pdem.run(scene=self.empty, overrides=["drive.amplitude=-1"])
        # threads=100000 reached OpenMP unchecked and crashed the interpreter.
        for threads in (100000, -1):
            with self.assertRaisesRegex(ValueError, r"threads must be an integer in \[0, 4096\]"):
                pdem.sweep(scene=self.empty, frequencies=[15.0], threads=threads)
            with self.assertRaisesRegex(ValueError, r"threads must be an integer in \[0, 4096\]"):
                pdem.resonance(scene=self.empty, threads=threads)

    def test_a_collision_dissipates_what_its_restitution_says(self):
        elastic = pdem.collide(v0=1.0, overrides=["contact.gamma_n=0", "contact.gamma_t=0"])
        self.assertAlmostEqual(elastic["e_n"], 1.0, delta=1e-6)
        # Head-on, two equal grains: what the relative motion loses, m_eff v^2 (1 - e_n^2) / 2, is E_coll.
        damped = pdem.collide(v0=1.0)
        self.assertGreater(damped["E_coll"], 0.0)
        self.assertLess(damped["e_n"], 1.0)
        expected = damped["E_in"] * (1.0 - damped["e_n"] ** 2)
        self.assertAlmostEqual(damped["E_coll"], expected, delta=1e-6 * damped["E_in"])
        self.assertLess(abs(damped["E_fric"]), 1e-12 * damped["E_in"])
        self.assertIsNone(damped["e_t"])
        oblique = pdem.collide(v0=1.0, angle=30.0, wall=True)
        self.assertIsNone(oblique["w2_out"])
        self.assertGreater(oblique["E_fric"], 0.0)
        with self.assertRaisesRegex(ValueError, r"v0 must be finite and in \(0, 1000\]"):
            pdem.collide(v0=0.0)
        with self.assertRaisesRegex(ValueError, "vt or angle, not both"):
            pdem.collide(vt=0.1, angle=10.0)

    def test_a_trace_follows_the_floor_of_the_empty_enclosure(self):
        t = pdem.trace(scene=self.empty, frequency=15.0, cycles=2)
        samples = t["samples"]
        self.assertEqual(samples["t"].shape, samples["floor"].shape)
        self.assertEqual(len(samples["t"]), 2 * 200 + 1)
        exact = pdem.model("sdof", [15.0], scene=self.empty)["columns"]["z_amp_empty"][0]
        swing = 0.5 * (samples["floor"].max() - samples["floor"].min())
        self.assertAlmostEqual(swing, exact, delta=2e-3 * exact)
        with self.assertRaisesRegex(ValueError, r"cycles must be in \[1, 1000\]"):
            pdem.trace(scene=self.empty, frequency=15.0, cycles=0)

    def test_check_passes_a_rerun_and_fails_a_tampered_reference(self):
        with tempfile.TemporaryDirectory() as folder:
            reference = os.path.join(folder, "run.json")
            # A sweep's document less its NumPy columns is what pdem sweep writes as sweep.json.
            result = pdem.sweep(scene=self.empty, frequencies=[15.0])
            del result["columns"]
            with open(reference, "w") as out:
                json.dump(result, out)
            report = pdem.check(reference)
            self.assertTrue(report["passed"], report)
            self.assertEqual(report["failed"], 0)
            self.assertGreater(len(report["checks"]), 5)
            result["points"][0]["z_amp"] *= 1.05
            with open(reference, "w") as out:
                json.dump(result, out)
            report = pdem.check(reference)
            self.assertFalse(report["passed"])
            self.assertEqual([c["field"] for c in report["checks"] if not c["passed"]], ["z_amp"])
            with self.assertRaisesRegex(ValueError, "the reference has no point 7"):
                pdem.check(reference, points=[7])

    def test_installed_scenes_are_found_by_name(self):
        self.assertIn("paper-optimum", pdem.scenes())
        here = os.getcwd()
        with tempfile.TemporaryDirectory() as elsewhere:
            os.chdir(elsewhere)
            try:
                r = pdem.model("sdof", [15.0], scene="paper-empty")
                self.assertTrue(r["meta"]["scene"].endswith("paper-empty.toml"))
                with self.assertRaisesRegex(ValueError, "nor an installed scene of that name.*paper-optimum"):
                    pdem.model("sdof", [15.0], scene="paper-nonesuch")
            finally:
                os.chdir(here)


if __name__ == "__main__":
    unittest.main(verbosity=2)
