#!/bin/bash
# extract_series.sh DATASET OUTPREFIX: features, loads, state of car1, car2 as CSV (h5dump)
for c in car1 car2; do for d in features loads state; do
  h5dump -d /cars/$c/$d -y -w 0 -o $2_${c}_$d.txt "$1" > /dev/null
done; done
