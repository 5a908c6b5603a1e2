"""Raw ADC cubes rendered from simulated propagation paths, and a radar DSP chain."""
