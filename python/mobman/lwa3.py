"""Writes the packaged LWA3 model as URDF (data/lwa3.urdf is this output):

    python -m mobman.lwa3 > python/mobman/data/lwa3.urdf
"""
from mobman.arm import Arm

if __name__ == "__main__":
    print(Arm.lwa3().to_urdf(), end="")
