// The names and letters of the pieces of an explained ray.
#include "explain/piece_category.h"

namespace strahl {

const char* to_string(PieceCategory c) {
    switch (c) {
        case PieceCategory::to_first_entry: return "camera to first entry";
        case PieceCategory::inside: return "entry to exit";
        case PieceCategory::inside_with_touches: return "entry to exit with touches between";
        case PieceCategory::after_last_exit: return "last exit to infinity";
        case PieceCategory::touches_only: return "touches only";
        case PieceCategory::miss: return "miss";
        case PieceCategory::between: return "exit to next entry";
        case PieceCategory::inside_from_start: return "inside from the start to the first exit";
        case PieceCategory::inside_to_infinity: return "inside to infinity, never leaving";
        case PieceCategory::surfaces_only: return "through surfaces only, never inside";
    }
    return "?";
}

char sheet_letter(PieceCategory c) {
    switch (c) {
        case PieceCategory::to_first_entry: return 'a';
        case PieceCategory::inside: return 'b';
        case PieceCategory::inside_with_touches: return 'c';
        case PieceCategory::after_last_exit: return 'd';
        case PieceCategory::touches_only: return 'e';
        case PieceCategory::miss: return 'f';
        case PieceCategory::between: return 'g';
        case PieceCategory::inside_from_start:
        case PieceCategory::inside_to_infinity:
        case PieceCategory::surfaces_only: return 0;
    }
    return 0;
}

bool is_inside(PieceCategory c) {
    return c == PieceCategory::inside || c == PieceCategory::inside_with_touches ||
           c == PieceCategory::inside_from_start || c == PieceCategory::inside_to_infinity;
}

std::string labelled(PieceCategory c) {
    char letter = sheet_letter(c);
    return letter ? std::string(1, letter) + ") " + to_string(c) : std::string(to_string(c));
}

}  // namespace strahl
