#!/usr/bin/python3
"""Writes tests/data/good_telemetry/ from tests/data/good (run it from anywhere).

The same cameras, points, observations and eop.csv as tests/data/good, but the measured
poses come from telemetry streams (FLIGHT-DATA.md "Telemetry streams"):
- attitude.csv at 4 Hz in windows of +-2 s around each exposure (gaps of 3 s between
  them), C_JE turning about the star tracker's axis 1 (east at the nadir image) at the
  orbital rate, and equal to the good set's C_JE at each exposure's t_utc;
- ephemeris.csv at 1 Hz, 10:14:59 to 10:15:29, with velocities: a circular polar orbit
  of radius 7048137 m over (0 N, 0 E) at the nadir image I2, 7500 m/s Earth-fixed;
- attitude_noise.csv: a Gauss-Markov error of 1, 1, 5 arcsec with tau 300 s;
- camera.csv with the clock columns (CAM1 12 ms late with a 2 ms prior, CAM2 none);
- images.csv with image_id, camera_id and t_utc only.
Numbers are printed with Python's repr (the shortest round-trip decimal, as the tool's
writer prints them, without a trailing ".0"), so the files read back exactly.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
GOOD = os.path.join(HERE, "..", "good")

DAY = "2026-06-21T10:"
RADIUS_M = 7048137.0
SPEED_MPS = 7500.0
OMEGA = SPEED_MPS / RADIUS_M  # rad/s, the orbital rate of this orbit
T_NADIR = 15 * 60 + 10.25  # seconds after 10:00 of the nadir image I2


def iso(seconds_after_ten):
    minutes, seconds = divmod(seconds_after_ten, 60.0)
    return "%s%02d:%09.6fZ" % (DAY, int(minutes), seconds)


def seconds_of(t_utc):
    assert t_utc.startswith(DAY) and t_utc.endswith("Z"), t_utc
    minutes, seconds = t_utc[len(DAY):-1].split(":")
    return int(minutes) * 60 + float(seconds)


def number(value):  # "2" rather than "2.0", as the tool's writer prints it
    text = repr(value)
    return text[:-2] if text.endswith(".0") else text


def multiply(a, b):  # Hamilton product, scalar first
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def data_lines(path):
    with open(path) as f:
        return [l.rstrip("\n") for l in f if l.strip() and not l.startswith("#")]


def write(name, lines, comments=()):
    with open(os.path.join(HERE, name), "w") as f:
        for c in comments:
            f.write("# " + c + "\n")
        for l in lines:
            f.write(l + "\n")


def main():
    header, *rows = data_lines(os.path.join(GOOD, "images.csv"))
    columns = header.split(",")
    images = [dict(zip(columns, r.split(","))) for r in rows]

    write("images.csv",
          ["image_id,camera_id,t_utc"] +
          [",".join((im["image_id"], im["camera_id"], im["t_utc"])) for im in images],
          ["tests/data/good's exposures; the poses come from attitude.csv and",
           "ephemeris.csv (written by make_good_telemetry.py)."])

    attitude = ["t_utc,qw_je,qx_je,qy_je,qz_je,sigma_st1_arcsec,sigma_st2_arcsec,"
                "sigma_st3_arcsec"]
    for im in images:
        t_image = seconds_of(im["t_utc"])
        q_image = tuple(float(im[c]) for c in ("qw_je", "qx_je", "qy_je", "qz_je"))
        for k in range(-8, 9):
            dt = 0.25 * k
            if k == 0:
                q = tuple(im[c] for c in ("qw_je", "qx_je", "qy_je", "qz_je"))
            else:
                # Tracking nadir on a northbound pass: a turn about the body's east axis.
                half = -0.5 * OMEGA * dt
                q = multiply(q_image, (math.cos(half), math.sin(half), 0.0, 0.0))
                norm = math.sqrt(sum(c * c for c in q))
                q = tuple(number(c / norm) for c in q)
            attitude.append(",".join((iso(t_image + dt),) + q + ("0.4", "0.4", "4")))
    write("attitude.csv", attitude,
          ["C_JE at 4 Hz, +-2 s around each exposure (make_good_telemetry.py)."])

    ephemeris = ["t_utc,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,sigma_pos_m"]
    for second in range(15 * 60 - 1, 15 * 60 + 30):
        phi = OMEGA * (second - T_NADIR)
        values = (RADIUS_M * math.cos(phi), 0.0, RADIUS_M * math.sin(phi),
                  -SPEED_MPS * math.sin(phi), 0.0, SPEED_MPS * math.cos(phi), 2.0)
        ephemeris.append(",".join([iso(second)] + [number(v) for v in values]))
    write("ephemeris.csv", ephemeris,
          ["A circular polar orbit at 1 Hz, over (0 N, 0 E) at I2 (make_good_telemetry.py)."])

    write("attitude_noise.csv",
          ["gm_sigma1_arcsec,gm_sigma2_arcsec,gm_sigma3_arcsec,gm_tau_s", "1,1,5,300"])

    camera_header, *camera_rows = data_lines(os.path.join(GOOD, "camera.csv"))
    clocks = {"CAM1": "0.012,0.002", "CAM2": "0,0"}
    write("camera.csv",
          [camera_header + ",time_offset_s,sigma_time_offset_s"] +
          [r + "," + clocks[r.split(",")[0]] for r in camera_rows],
          ["tests/data/good's cameras with clock columns: CAM1 12 ms late (prior sd",
           "2 ms), CAM2 on time."])

    for name in ("points.csv", "observations.csv", "eop.csv"):
        with open(os.path.join(GOOD, name)) as f:
            content = f.read()
        with open(os.path.join(HERE, name), "w") as f:
            f.write(content)


if __name__ == "__main__":
    main()
