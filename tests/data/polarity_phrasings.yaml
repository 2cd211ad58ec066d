# Polarity: does the stored rule say what the operator said? Written as an operator would type
# them, before the parser's polarity rules existed, and not used to tune them (a separate,
# smaller development list lives in tests/unit/correction/test_polarity.py). Each sentence answers an
# ALERT about containment; the expected reading:
#   relax   -> "an object counts as inside if any part of it is inside" (partial containment ok)
#   tighten -> "objects must be entirely inside"
#   unsure  -> nothing stored; the operator is asked to say it again
relax:
  - half in the basket is good enough for me
  - it's fine if a bit of it hangs over the edge
  - I don't mind if it pokes out a little
  - stop being so picky, partly in is ok
  - you're too strict, a bit outside still counts
  - no need for it to be completely inside
  - it needn't be fully in the container
  - being partially in the box is acceptable
  - relax the containment check please
  - that one was fine, it only sticks out slightly
  - count it even if part of it is outside
  - mostly inside is alright
  - objects hanging over the rim are ok
  - it does not have to be entirely in the basket
  - accept it when only part of the fruit is inside
tighten:
  - no, partly inside doesn't count
  - it is not okay when it sticks out
  - sticking out over the rim is not acceptable
  - the whole object has to be in the basket
  - only count it if it's completely inside
  - half in is not good enough
  - be stricter, nothing may stick out
  - I want every object fully inside the container
  - don't accept objects that hang over the edge
  - it must not poke out of the box
  - partial containment is not fine
  - if any part is outside, that's a failure
unsure:
  - hmm the basket thing, whatever
  - inside outside, you decide
