# A third polarity set, written before the second round of polarity rules (after
# polarity_phrasings_v2.yaml had shown two inversions) and never used to change them.
relax:
  - the banana poking out a bit is no big deal
  - let it pass when it is mostly in the basket
  - sticking out slightly shouldn't make it fail
  - partially inside objects are a success too
  - don't reject it if a corner is outside
  - it's good if the bulk of it is inside
  - overhanging the rim a little is allowed
tighten:
  - only accept objects that are entirely inside
  - a partly inside object should fail
  - no overhang allowed
  - stop passing objects that stick out of the basket
  - if it hangs over the rim it's not a success
  - the fruit may not stick out at all
unsure:
  - the basket again?
  - about the containment
