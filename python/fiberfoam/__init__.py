"""Post-processing helpers shared by fiberFoam's tutorials and validation."""
