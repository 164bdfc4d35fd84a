# Case files the bench scripts share (sourced by end_to_end.sh and
# csv_vs_summary.sh).

# Eleven fins, P0 = 6e5 Pa, ND 0 .. 99 999, on standard output.
eleven_fins_nd100k() {
  printf '[operating]\np0 = 6.0e5\nt0 = 300.0\npe = 1.0e5\n\n[geometry]\nradius = 0.12\npitch = 7.9e-3\nheight = 5.0e-3\n'
  printf 'gaps = [1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4]\n\n'
  printf '[mode]\nfrequency = 2450.0\ntorsion_centre = 3.95e-3\namplitude = 1.0e-4\nnodal_diameters = ['
  seq -s ', ' 0 99999 | tr -d '\n'
  printf ']\n'
}
