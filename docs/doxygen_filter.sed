# Input filter of docs/Doxyfile (FILTER_PATTERNS), applied to headers as doxygen reads them; the
# files themselves are not changed. Doxygen ends a brief description at the first ". ", so
# "book eq. 6.54" or "e.g. a" would cut it short; "\ " after the abbreviation keeps the sentence.
/\/\/\//s/(^|[^[:alnum:]_])(eq|eqs|ch|e\.g|i\.e|cf|vs)\. /\1\2.\\ /gI
