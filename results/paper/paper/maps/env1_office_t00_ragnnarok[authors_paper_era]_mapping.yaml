image: env1_office_t00_ragnnarok[authors_paper_era]_mapping.pgm
resolution: 0.1
origin:
- -2.4301282663263675
- -5.078838233576092
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
