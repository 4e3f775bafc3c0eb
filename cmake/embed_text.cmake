# Writes the text file IN as a C++ raw string literal into OUT (cmake -DIN=... -DOUT=... -P).
file(READ "${IN}" text)
file(WRITE "${OUT}" "R\"blastsph_embed(${text})blastsph_embed\"\n")
