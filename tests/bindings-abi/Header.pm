# Reads capi/include/mfp.h into the model tests/check-bindings-abi.pl holds the bindings to:
#   consts   { MFP_X => value }   every #define MFP_* with a value, and every enum value
#   skipped  [ "MFP_X: why" ]     the defines left out: function-like macros, MFP_API (the export
#                                 attribute, not a value) and valueless ones (the include guard)
#   structs  { mfp_x => [ [field, type], ... ] }, fields in declaration order
#   opaque   { mfp_x => 1 }       typedef struct mfp_x mfp_x; without a body
#   typedefs { mfp_x => type }    of a scalar, an enum (i32) or a function pointer
#   funcs    { mfp_x => { ret => type, params => [type, ...] } }
#   layouts  { MFP_X => { struct, field, type } }   a struct size written as where a field ends,
#                                 ((uint32_t)(offsetof(S, F) + sizeof(T))) (the MFP_SIZE_2_0_*):
#                                 T must be F's type (any pointer: void *; an array [E; N]:
#                                 N * sizeof(E)), type is F's type
# Types are spelt one way, Rust's spelling of the C type, which the binding checks compare with:
#   int32_t i32, uint32_t u32, uint64_t u64, size_t usize, float f32, double f64, char c_char,
#   void void; typedef and struct names as they are; T * -> *mut T and const T * -> *const T
#   (the const is the pointee's, so T *const * -> *const *mut T); T name[N] -> [T; N] with N's
#   value (a literal or an MFP_ constant); R (*name)(A a, B b) -> fn(A, B) -> R.
package Header;
use strict;
use warnings;
use Text;

my %C_SCALAR = (int32_t => 'i32', uint32_t => 'u32', uint64_t => 'u64', size_t => 'usize',
                float => 'f32', double => 'f64', char => 'c_char', void => 'void');

sub read {
    my ($path) = @_;
    my $raw = Text::slurp($path);
    my $h = { path => $path, consts => {}, skipped => [], structs => {}, struct_order => [],
              opaque => {}, typedefs => {}, funcs => {}, func_order => [], layouts => {}, errors => [] };
    read_defines($h, $raw);
    my $text = Text::strip_comments($raw);
    $text =~ s/^\s*#[^\n]*//mg;
    read_enums($h, \$text);
    while ($text =~ s/typedef\s+struct\s+(\w+)\s*\{([^}]*)\}\s*(\w+)\s*;//) {
        $h->{structs}{$3} = [map { declarators($h, $_) } Text::split_top($2, ';')];
        push @{ $h->{struct_order} }, $3;
    }
    check_layouts($h);
    $h->{opaque}{$2} = 1 while $text =~ s/typedef\s+struct\s+(\w+)\s+(\w+)\s*;//;
    while ($text =~ s/typedef\s+([^;]*?\(\s*\*\s*\w+\s*\)\s*\([^;]*\))\s*;//) {
        my ($name, $type) = declaration($h, $1);
        $h->{typedefs}{$name} = $type;
    }
    while ($text =~ s/typedef\s+([^;(]*)\s*;//) {
        my ($name, $type) = declaration($h, $1);
        $h->{typedefs}{$name} = $type;
    }
    while ($text =~ s/MFP_API\s+([^;]*?)\b(\w+)\s*\(([^;]*)\)\s*;//) {
        my ($ret, $name, $params) = ($1, $2, $3);
        $h->{funcs}{$name} = { ret => c_type($h, tokens($ret)), params => [param_types($h, $params)] };
        push @{ $h->{func_order} }, $name;
    }
    # Whatever is left but the extern "C" braces is something this reader does not know.
    $text =~ s/extern\s+"C"\s*\{|^\s*\}\s*$//mg;
    push @{ $h->{errors} }, map { "cannot read '" . join(' ', split ' ') . "'" } grep { /\S/ } split /;/, $text;
    return $h;
}

sub read_defines {
    my ($h, $raw) = @_;
    for my $line (split /\n/, $raw) {
        next unless $line =~ /^\s*#\s*define\s+(MFP_\w+)(\(?)\s*(.*?)\s*(?:\/\*.*|\/\/.*)?$/;
        my ($name, $paren, $value) = ($1, $2, $3);
        if ($paren) { push @{ $h->{skipped} }, "$name: a function-like macro, not a value"; next }
        if ($name eq 'MFP_API') { next }
        if ($value eq '') { push @{ $h->{skipped} }, "$name: no value (the include guard)"; next }
        if ($value =~ /^\(\(uint32_t\)\(offsetof\((\w+),\s*(\w+)\)\s*\+\s*(.+?)\)\)$/) {
            $h->{layouts}{$name} = { struct => $1, field => $2, size => $3 };
            next;
        }
        my $v = Text::int_value($value);
        if (!defined $v) { push @{ $h->{errors} }, "$name: its value '$value' is not an integer literal"; next }
        $h->{consts}{$name} = $v;
    }
    push @{ $h->{skipped} }, "MFP_API: the export attribute (dllexport/dllimport/visibility), not a value"
        if $raw =~ /#\s*define\s+MFP_API\b/;
}

# Each layout constant's size term is the size of its field: sizeof(the field's type), sizeof(void *)
# for any pointer, N * sizeof(E) for an array [E; N].
sub check_layouts {
    my ($h) = @_;
    for my $name (sort keys %{ $h->{layouts} }) {
        my $l = $h->{layouts}{$name};
        my ($field) = grep { $_->[0] eq $l->{field} } @{ $h->{structs}{ $l->{struct} } // [] };
        if (!$field) { push @{ $h->{errors} }, "$name: $l->{struct} has no field $l->{field}"; next }
        $l->{type} = $field->[1];
        my $size;
        if ($l->{size} =~ /^(\w+)\s*\*\s*sizeof\((.+)\)$/) {
            my $n = $h->{consts}{$1} // Text::int_value($1);
            $size = '[' . c_type($h, tokens($2)) . '; ' . ($n // $1) . ']';
        } elsif ($l->{size} =~ /^sizeof\((.+)\)$/) {
            $size = c_type($h, tokens($1));
            $size = $l->{type} if $size =~ /^\*\w+ void$/ && $l->{type} =~ /^\*/;
        }
        push @{ $h->{errors} }, "$name: '$l->{size}' is not the size of $l->{struct}.$l->{field} ($l->{type})"
            unless defined $size && $size eq $l->{type};
    }
}

# enum [tag] { A = 1, B, ... } [name]; each value becomes a constant, the enum type an i32.
sub read_enums {
    my ($h, $text) = @_;
    while ($$text =~ s/(typedef\s+)?enum\s+(\w+)?\s*\{([^}]*)\}\s*(\w*)\s*;//) {
        my $next = 0;
        for my $item (Text::split_top($3, ',')) {
            my ($name, $value) = $item =~ /^(\w+)\s*(?:=\s*(.+))?$/;
            $next = $h->{consts}{$value} // Text::int_value($value) if defined $value;
            push @{ $h->{errors} }, "enum value $name: '$value' is not an integer" unless defined $next;
            $h->{consts}{$name} = $next++;
        }
        $h->{typedefs}{$4} = 'i32' if $1 && $4;
    }
}

sub tokens { return $_[0] =~ /(\*|\[[^\]]*\]|\w+)/g }

# Type tokens ("const", one type word, "*", "const" after a star) -> the model's spelling.
sub c_type {
    my ($h, @tok) = @_;
    my ($const, @words) = (0);
    while (@tok && $tok[0] ne '*') {
        my $w = shift @tok;
        if ($w eq 'const') { $const = 1 } else { push @words, $w }
    }
    die "check-bindings-abi: $h->{path}: cannot read the type '@words'\n" unless @words == 1;
    my $type = $C_SCALAR{ $words[0] } // $words[0];
    while (@tok) {
        shift @tok;
        $type = ($const ? '*const ' : '*mut ') . $type;
        $const = 0;
        if (@tok && $tok[0] eq 'const') { shift @tok; $const = 1 }
    }
    return $type;
}

# One declaration ("const mfp_ray *rays", "mfp_limb_pose limbs[4]", "void *(*alloc)(size_t size)")
# -> (name, type).
sub declaration {
    my ($h, $text) = @_;
    if ($text =~ /^(.*?)\(\s*\*\s*(\w+)\s*\)\s*\((.*)\)\s*$/s) {
        my ($ret, $name, $params) = ($1, $2, $3);
        return ($name, 'fn(' . join(', ', param_types($h, $params)) . ') -> ' . c_type($h, tokens($ret)));
    }
    my @tok = tokens($text);
    my $dim;
    if ($tok[-1] =~ /^\[\s*(.*?)\s*\]$/) { $dim = $1; pop @tok }
    my $name = pop @tok;
    my $type = c_type($h, @tok);
    return ($name, $type) unless defined $dim;
    my $n = $h->{consts}{$dim} // Text::int_value($dim);
    die "check-bindings-abi: $h->{path}: cannot read the array length '$dim' of $name\n" unless defined $n;
    return ($name, "[$type; $n]");
}

# A struct member, possibly several declarators on one type ("mfp_vec3 hip, knee, ankle").
sub declarators {
    my ($h, $member) = @_;
    return [declaration($h, $member)] if $member =~ /\(\s*\*/;
    my ($first, @more) = Text::split_top($member, ',');
    my ($base) = $first =~ /^((?:const\s+)?\w+(?:\s+const)?)/;
    return map { [declaration($h, $_)] } $first, map { "$base $_" } @more;
}

sub param_types {
    my ($h, $params) = @_;
    return () if $params =~ /^\s*(void)?\s*$/;
    return map { (declaration($h, $_))[1] } Text::split_top($params, ',');
}

1;
