#!/usr/bin/python3
"""The OpenCV-written test files of tests/io/opencv_camera_test.cc (README.md here).

Run with Debian's python3-opencv (apt-get install python3-opencv; /usr/bin/python3):
    tests/data/opencv/make_opencv_files.py          # (re)writes the files of this folder
    tests/data/opencv/make_opencv_files.py --check  # cv2 reads boresight's own output
Everything is written by cv2.FileStorage and cv2.projectPoints; nothing by hand.
"""
import os
import sys

import cv2
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))

# A 2048 x 1536 camera of 3.45 um pixels (about 8.5 mm focal length), calibrated with
# square pixels (CALIB_FIX_ASPECT_RATIO: fx = fy), full-precision numbers as
# cv2.calibrateCamera gives them, and OpenCV's five-term distortion k1 k2 p1 p2 k3.
WIDTH, HEIGHT = 2048, 1536
FX = 2456.7891234567891
CX, CY = 1023.4567890123457, 767.89012345678901
DIST = [-0.081234567890123457, 0.015678901234567890, 2.3456789012345679e-4,
        -1.2345678901234568e-4, -0.0012345678901234568]  # k1 k2 p1 p2 k3


def camera_matrix(fx=FX, fy=FX):
    return np.array([[fx, 0.0, CX], [0.0, fy, CY], [0.0, 0.0, 1.0]])


def write(name, matrix, dist, extra=True):
    fs = cv2.FileStorage(os.path.join(HERE, name), cv2.FILE_STORAGE_WRITE)
    if extra:  # what OpenCV's calibration sample writes besides (read past by boresight)
        fs.write("calibration_time", "2026-01-15 10:00:00")
        fs.write("nframes", 25)
    fs.write("image_width", WIDTH)
    fs.write("image_height", HEIGHT)
    fs.write("flags", cv2.CALIB_FIX_ASPECT_RATIO)
    fs.write("camera_matrix", matrix)
    fs.write("distortion_coefficients", np.array([dist]))
    if extra:
        fs.write("avg_reprojection_error", 0.1234)
    fs.release()


def make():
    for ext in ("yaml", "json"):
        write("calibration." + ext, camera_matrix(), DIST)
    # Accepted: four coefficients (k3 = 0), fourteen with every term after k3 zero.
    write("four_terms.yaml", camera_matrix(), DIST[:4], extra=False)
    write("fourteen_terms_zero.json", camera_matrix(), DIST + [0.0] * 9, extra=False)
    # Refused (tests/data/bad_cli/camera_*): the rational model's k4 k5 k6, non-finite
    # values as cv2 writes them (.Inf, .Nan: not JSON), fx != fy.
    write("rational.yaml", camera_matrix(), DIST + [0.01, 0.0, 0.0], extra=False)
    nan_k = camera_matrix()
    nan_k[1][2] = np.nan
    write("nan.yaml", nan_k, DIST, extra=False)
    inf_k = camera_matrix()
    inf_k[0][2] = np.inf
    write("inf.json", inf_k, DIST, extra=False)
    write("fx_ne_fy.yaml", camera_matrix(FX, FX * 1.001), DIST, extra=False)

    # OpenCV's own projection of points in its camera frame (x right, y down, z
    # forward) across the frame and beyond the principal point in every direction.
    points = []
    for z in (1.0, 7.5, 1000.0):
        for a in np.linspace(-0.40, 0.40, 5):
            for b in np.linspace(-0.30, 0.30, 5):
                points.append([a * z, b * z, z])
    points = np.array(points)
    pixels, _ = cv2.projectPoints(points, np.zeros(3), np.zeros(3), camera_matrix(),
                                  np.array(DIST))
    with open(os.path.join(HERE, "projections.csv"), "w") as f:
        f.write("# cv2.projectPoints of calibration.yaml's camera, OpenCV %s\n"
                % cv2.__version__)
        f.write("x,y,z,col_px,row_px\n")
        for p, q in zip(points, pixels.reshape(-1, 2)):
            f.write(",".join("%.17g" % v for v in (*p, *q)) + "\n")


def check():
    """cv2 reads what boresight wrote (written_by_boresight.*) as calibration.yaml."""
    want = cv2.FileStorage(os.path.join(HERE, "calibration.yaml"), cv2.FILE_STORAGE_READ)
    for ext in ("yaml", "json"):
        fs = cv2.FileStorage(os.path.join(HERE, "written_by_boresight." + ext),
                             cv2.FILE_STORAGE_READ)
        for key in ("camera_matrix", "distortion_coefficients"):
            got, exp = fs.getNode(key).mat(), want.getNode(key).mat()
            assert got.dtype == np.float64 and np.array_equal(got, exp), (ext, key, got, exp)
        for key in ("image_width", "image_height"):
            assert fs.getNode(key).isInt() and fs.getNode(key).real() == \
                want.getNode(key).real(), (ext, key)
        print("written_by_boresight.%s: cv2 %s reads the same numbers, bit for bit"
              % (ext, cv2.__version__))


if __name__ == "__main__":
    check() if sys.argv[1:] == ["--check"] else make()
