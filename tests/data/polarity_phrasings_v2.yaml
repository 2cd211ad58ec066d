# A second polarity set, written after the polarity rules and never used to change them: the
# first set (polarity_phrasings.yaml) was read while the rules were written, so it is not a
# held-out measure. Same labels.
relax:
  - a little overhang is no problem
  - who cares if it's half out, that's a success
  - partway in should pass
  - treat it as inside when most of it is in
  - ok if the tip is outside the box
  - you can count partially contained objects
  - it doesn't need to be 100% inside
  - close enough, a bit sticking out is fine
  - quit rejecting objects that are just slightly out
  - dont fail it just because part of the banana is out
tighten:
  - nope, it has to be all the way in
  - objects that overhang must not pass
  - a fruit partly outside is a fail
  - require full containment from now on
  - I only accept it if nothing sticks out
  - half out isn't fine at all
  - stop accepting objects that stick out
  - it should be completely inside, not halfway
unsure:
  - containment, hmm
  - look at the basket again
