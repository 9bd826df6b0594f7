"""Code shared by the motif generators in scripts/motifs/ (Python 3 standard library only).

common   vector helpers, SVG number and document formatting, writing a style's files
pen      the pen/brush stroke engine of alchemic.py and calligraphy.py: swept nib outlines,
         polygon union and Bezier fitting
contour  the dense-polygon toolkit of floral.py and nouveau.py: ribbons, offsets and
         smooth few-node Bezier paths

The generators put their own folder on sys.path and import these as motiflib.common etc.
"""
