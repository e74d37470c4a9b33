// Fixture for tools/check_function_size.py: each function below breaks the rule by one (101
// lines end - line, lambdas nested 4 deep, a 101-line lambda ctags does not tag); the check must
// reject every one. Not compiled.

namespace fixture {

int over_limit(int x) {
    x += 0;
    x += 1;
    x += 2;
    x += 3;
    x += 4;
    x += 5;
    x += 6;
    x += 7;
    x += 8;
    x += 9;
    x += 10;
    x += 11;
    x += 12;
    x += 13;
    x += 14;
    x += 15;
    x += 16;
    x += 17;
    x += 18;
    x += 19;
    x += 20;
    x += 21;
    x += 22;
    x += 23;
    x += 24;
    x += 25;
    x += 26;
    x += 27;
    x += 28;
    x += 29;
    x += 30;
    x += 31;
    x += 32;
    x += 33;
    x += 34;
    x += 35;
    x += 36;
    x += 37;
    x += 38;
    x += 39;
    x += 40;
    x += 41;
    x += 42;
    x += 43;
    x += 44;
    x += 45;
    x += 46;
    x += 47;
    x += 48;
    x += 49;
    x += 50;
    x += 51;
    x += 52;
    x += 53;
    x += 54;
    x += 55;
    x += 56;
    x += 57;
    x += 58;
    x += 59;
    x += 60;
    x += 61;
    x += 62;
    x += 63;
    x += 64;
    x += 65;
    x += 66;
    x += 67;
    x += 68;
    x += 69;
    x += 70;
    x += 71;
    x += 72;
    x += 73;
    x += 74;
    x += 75;
    x += 76;
    x += 77;
    x += 78;
    x += 79;
    x += 80;
    x += 81;
    x += 82;
    x += 83;
    x += 84;
    x += 85;
    x += 86;
    x += 87;
    x += 88;
    x += 89;
    x += 90;
    x += 91;
    x += 92;
    x += 93;
    x += 94;
    x += 95;
    x += 96;
    x += 97;
    x += 98;
    x += 99;
}

int four_deep(int x) {
    auto one = [&](int a) {
        auto two = [&](int b) {
            auto three = [&](int c) {
                auto four = [&](int d) { return a + b + c + d; };
                return four(c);
            };
            return three(b);
        };
        return two(a);
    };
    return one(x);
}

int four_deep_templated(int x) {
    auto one = [&](int a) {
        return [&]() {
            return [&](int c) {
                return []<class T>(T t) { return t; }(a + c);
            }(a);
        }();
    };
    return one(x);
}

const auto long_templated_lambda = []<class T>(T y) {
    y += 0;
    y += 1;
    y += 2;
    y += 3;
    y += 4;
    y += 5;
    y += 6;
    y += 7;
    y += 8;
    y += 9;
    y += 10;
    y += 11;
    y += 12;
    y += 13;
    y += 14;
    y += 15;
    y += 16;
    y += 17;
    y += 18;
    y += 19;
    y += 20;
    y += 21;
    y += 22;
    y += 23;
    y += 24;
    y += 25;
    y += 26;
    y += 27;
    y += 28;
    y += 29;
    y += 30;
    y += 31;
    y += 32;
    y += 33;
    y += 34;
    y += 35;
    y += 36;
    y += 37;
    y += 38;
    y += 39;
    y += 40;
    y += 41;
    y += 42;
    y += 43;
    y += 44;
    y += 45;
    y += 46;
    y += 47;
    y += 48;
    y += 49;
    y += 50;
    y += 51;
    y += 52;
    y += 53;
    y += 54;
    y += 55;
    y += 56;
    y += 57;
    y += 58;
    y += 59;
    y += 60;
    y += 61;
    y += 62;
    y += 63;
    y += 64;
    y += 65;
    y += 66;
    y += 67;
    y += 68;
    y += 69;
    y += 70;
    y += 71;
    y += 72;
    y += 73;
    y += 74;
    y += 75;
    y += 76;
    y += 77;
    y += 78;
    y += 79;
    y += 80;
    y += 81;
    y += 82;
    y += 83;
    y += 84;
    y += 85;
    y += 86;
    y += 87;
    y += 88;
    y += 89;
    y += 90;
    y += 91;
    y += 92;
    y += 93;
    y += 94;
    y += 95;
    y += 96;
    y += 97;
    y += 98;
    return y;
};

}  // namespace fixture
