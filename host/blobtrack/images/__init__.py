# SPDX-License-Identifier: MIT
"""Image corpora and file formats."""
from .generators import (
           ADVERSARIAL,
           CLASSES,
           SALT_PEPPER_SIZES,
           Scene,
           adversarial,
           generate,
           led_scene,
           random_objects,
           salt_pepper,
)
from .pgm import ImageFormatError, read_image, read_pgm, read_text, write_pgm, write_text

__all__ = [
           "ADVERSARIAL",
           "CLASSES",
           "SALT_PEPPER_SIZES",
           "ImageFormatError",
           "Scene",
           "adversarial",
           "generate",
           "led_scene",
           "random_objects",
           "read_image",
           "read_pgm",
           "read_text",
           "salt_pepper",
           "write_pgm",
           "write_text",
]
